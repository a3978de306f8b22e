#pragma once
// STL triangle meshes, ASCII and binary. Reading merges coincident vertices so that edges are
// shared; lengths are taken as stored, times `scale` (e.g. 1e-3 for a file in millimetres).
#include <filesystem>

#include "geometry/triangle_mesh.hpp"

namespace spreadsim::geometry {

// Detects the format; errors (spreadsim::Error) name the file and, for ASCII, the line.
TriangleMesh read_stl(const std::filesystem::path& file, double scale = 1.0);
void write_stl_ascii(const std::filesystem::path& file, const TriangleMesh& mesh);
void write_stl_binary(const std::filesystem::path& file, const TriangleMesh& mesh);

}  // namespace spreadsim::geometry
