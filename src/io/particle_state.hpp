#pragma once
// Reading a particle state for analysis: a CSV/benchmark table (io/particle_table.hpp) or a VTK
// PolyData frame (.vtp: points plus a "radius" point array, binary as spreadsim writes them, or a
// "diameter" array, as its older ASCII frames had).
#include <filesystem>
#include <vector>

#include "analysis/sphere.hpp"

namespace spreadsim::io {

// Chosen by extension: `.vtp` is a frame, anything else a table. Errors name the file.
std::vector<analysis::Sphere> read_spheres(const std::filesystem::path& file);

}  // namespace spreadsim::io
