#pragma once
// ParaView output: one VTK XML PolyData file (.vtp) per frame, listed in a .pvd collection.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "dem/particles.hpp"

namespace spreadsim::io {

// Points with point data id, diameter, velocity and angular_velocity (ASCII, SI units).
void write_vtp(const std::filesystem::path& file, const dem::ParticleStore& particles);

class FrameSeries {
 public:
  // Frames go to `folder/frames/frame_NNNNNN.vtp`, the collection to `folder/frames.pvd`.
  explicit FrameSeries(std::filesystem::path folder);
  void write(const dem::ParticleStore& particles, double time);
  void finish() const;  // writes the .pvd
  std::size_t count() const { return frames_.size(); }

 private:
  std::filesystem::path folder_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace spreadsim::io
