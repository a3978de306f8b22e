#pragma once
// ParaView output: one VTK XML PolyData file (.vtp) per frame, listed in a .pvd collection.
#include <filesystem>
#include <string>
#include <span>
#include <utility>
#include <vector>

#include "dem/particles.hpp"
#include "geometry/triangle_mesh.hpp"

namespace spreadsim::io {

// Points with point data id, diameter, velocity and angular_velocity (ASCII, SI units).
void write_vtp(const std::filesystem::path& file, const dem::ParticleStore& particles);

// The triangles of a surface (already placed in the world frame) as polygons.
void write_mesh_vtp(const std::filesystem::path& file, const geometry::TriangleMesh& mesh);

// A time series for ParaView: per frame, the particles (part 0) and each body (parts 1...)
// in `folder/frames/` (frame_NNNNNN.vtp, <body>_NNNNNN.vtp), listed in `folder/frames.pvd`.
class FrameSeries {
 public:
  explicit FrameSeries(std::filesystem::path folder);
  // Bodies must come with the same names in every frame.
  void write(const dem::ParticleStore& particles, double time, std::span<const geometry::TriangleMesh> bodies = {});
  void finish() const;  // writes the .pvd
  std::size_t count() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  // Continues a series whose frames at `times` are already on disk (after a restart); later
  // frames are written again.
  void resume(std::vector<double> times, std::vector<std::string> body_names);

 private:
  std::string file_name(const std::string& series, std::size_t frame) const;
  std::filesystem::path folder_;
  std::vector<double> times_;
  std::vector<std::string> body_names_;
};

}  // namespace spreadsim::io
