#include "io/particle_state.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/particle_table.hpp"

namespace spreadsim::io {
namespace {

// The text between the opening tag of the ASCII DataArray called `name` and its closing tag.
std::string data_array(const std::string& xml, const std::string& name, const std::string& file) {
  const std::size_t at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) throw Error(file + ": no DataArray named '" + name + "'");
  const std::size_t tag_end = xml.find('>', at);
  const std::size_t close = xml.find("</DataArray>", tag_end);
  const std::size_t tag_start = xml.rfind("<DataArray", at);
  if (tag_end == std::string::npos || close == std::string::npos || tag_start == std::string::npos)
    throw Error(file + ": DataArray '" + name + "' is not closed");
  if (xml.substr(tag_start, tag_end - tag_start).find("format=\"ascii\"") == std::string::npos)
    throw Error(file + ": DataArray '" + name + "' is not ASCII (only ASCII frames are read)");
  return xml.substr(tag_end + 1, close - tag_end - 1);
}

std::vector<double> numbers(const std::string& text, const std::string& file, const std::string& name) {
  std::vector<double> values;
  std::istringstream in(text);
  for (double v; in >> v;) values.push_back(v);
  if (!in.eof()) throw Error(file + ": DataArray '" + name + "' holds something that is not a number");
  return values;
}

std::vector<analysis::Sphere> read_vtp(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string file = path.string();
  const auto points = numbers(data_array(xml, "position", file), file, "position");
  const auto diameters = numbers(data_array(xml, "diameter", file), file, "diameter");
  if (points.size() != 3 * diameters.size())
    throw Error(file + ": " + std::to_string(points.size() / 3) + " points but " +
                std::to_string(diameters.size()) + " diameters");
  std::vector<analysis::Sphere> spheres(diameters.size());
  for (std::size_t i = 0; i < spheres.size(); ++i)
    spheres[i] = {{points[3 * i], points[3 * i + 1], points[3 * i + 2]}, 0.5 * diameters[i]};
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
