#pragma once
// ParaView output: one VTK XML PolyData file (.vtp, compressed binary) per frame and series,
// each series listed in its own .pvd collection.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "dem/particles.hpp"
#include "geometry/triangle_mesh.hpp"

namespace spreadsim::io {

// Particles as vertex cells at their centres (Float32, SI units) with point data radius, id,
// velocity, angular_velocity, force and contacts (how many particles and surfaces each touches,
// one count per particle).
void write_vtp(const std::filesystem::path& file, const dem::ParticleStore& particles,
               std::span<const std::uint16_t> contacts);

// The triangles of a surface (already placed in the world frame) as polygons.
void write_mesh_vtp(const std::filesystem::path& file, const geometry::TriangleMesh& mesh);

// A time series for ParaView: per frame, the particles and each surface, in `folder/frames/`
// (particles_NNNNNN.vtp, <surface>_NNNNNN.vtp), one collection per series in the folder
// (particles.pvd, <surface>.pvd), so that each opens as its own object.
class FrameSeries {
 public:
  explicit FrameSeries(std::filesystem::path folder);
  // Surfaces must come with the same names in every frame.
  void write(const dem::ParticleStore& particles, std::span<const std::uint16_t> contacts,
             double time, std::span<const geometry::TriangleMesh> surfaces = {});
  void finish() const;  // writes the .pvd files
  std::size_t count() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  // Continues a series whose frames at `times` are already on disk (after a restart); later
  // frames are written again.
  void resume(std::vector<double> times, std::vector<std::string> surface_names);

  static constexpr const char* particle_series = "particles";

 private:
  std::string file_name(const std::string& series, std::size_t frame) const;
  void write_collection(const std::string& series) const;
  std::filesystem::path folder_;
  std::vector<double> times_;
  std::vector<std::string> surface_names_;
};

}  // namespace spreadsim::io
