#include "io/particle_state.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/particle_table.hpp"
#include "io/vtk_xml.hpp"

namespace spreadsim::io {
namespace {

// A frame's centres and radii: spreadsim's binary frames hold `radius`, its older ASCII ones
// `diameter`.
std::vector<analysis::Sphere> read_vtp(const std::filesystem::path& path) {
  const VtkXmlFile vtp(path);
  const std::string file = path.string();
  const std::vector<double> points = vtp.array("position").values;
  const bool has_radius = vtp.has("radius");
  const std::vector<double> sizes = vtp.array(has_radius ? "radius" : "diameter").values;
  if (points.size() != 3 * sizes.size())
    throw Error(file + ": " + std::to_string(points.size() / 3) + " points but " +
                std::to_string(sizes.size()) + (has_radius ? " radii" : " diameters"));
  std::vector<analysis::Sphere> spheres(sizes.size());
  for (std::size_t i = 0; i < spheres.size(); ++i)
    spheres[i] = {{points[3 * i], points[3 * i + 1], points[3 * i + 2]},
                  has_radius ? sizes[i] : 0.5 * sizes[i]};
  return spheres;
}

}  // namespace

std::vector<analysis::Sphere> read_spheres(const std::filesystem::path& file) {
  if (file.extension() == ".vtp") return read_vtp(file);
  std::vector<analysis::Sphere> spheres;
  for (const auto& r : read_particle_table(file)) spheres.push_back({r.position, 0.5 * r.diameter});
  return spheres;
}

}  // namespace spreadsim::io
