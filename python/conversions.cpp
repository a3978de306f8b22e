#include "conversions.hpp"

#include <pybind11/stl/filesystem.h>

#include "core/error.hpp"
#include "io/map_report.hpp"
#include "io/particle_state.hpp"

namespace spreadsim::python {

namespace py = pybind11;

py::object to_python(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

py::array_t<double> map_array(const analysis::Map2D& map, double scale) {
  py::array_t<double> array({map.ny, map.nx});
  auto view = array.mutable_unchecked<2>();
  for (std::size_t iy = 0; iy < map.ny; ++iy)
    for (std::size_t ix = 0; ix < map.nx; ++ix) view(iy, ix) = scale * map.at(ix, iy);
  return array;
}

py::array_t<double> image_array(const xray::Image& image) {
  py::array_t<double> array({image.height, image.width});
  auto view = array.mutable_unchecked<2>();
  for (std::size_t row = 0; row < image.height; ++row)
    for (std::size_t column = 0; column < image.width; ++column)
      view(row, column) = image.at(column, row);
  return array;
}

py::array_t<double> array_of(const std::vector<double>& values, double scale) {
  py::array_t<double> array(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) array.mutable_at(i) = scale * values[i];
  return array;
}

std::vector<double> numbers_of(const py::handle& object, const std::string& what) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  if (!array || array.ndim() != 1)
    throw Error(what + ": must be a sequence of numbers (a 1-D array)");
  return {array.data(), array.data() + array.size()};
}

// Spheres from a state file, or from arrays 'position' (n, 3) and 'radius' (n,) in metres.
std::vector<analysis::Sphere> spheres_of(const py::object& state, const std::string& command,
                                         std::string& name) {
  if (!py::isinstance<py::dict>(state)) {
    const std::filesystem::path file = state.cast<std::filesystem::path>();
    name = file.string();
    return io::read_spheres(file);
  }
  name = "the arrays";
  const auto position = py::array_t<double, py::array::c_style | py::array::forcecast>(
      state.cast<py::dict>()["position"]);
  const auto radius = py::array_t<double, py::array::c_style | py::array::forcecast>(
      state.cast<py::dict>()["radius"]);
  if (position.ndim() != 2 || position.shape(1) != 3 || radius.ndim() != 1 ||
      radius.shape(0) != position.shape(0))
    throw Error(command +
                ": the arrays need 'position' of shape (n, 3) and 'radius' of shape (n,)");
  std::vector<analysis::Sphere> spheres(radius.shape(0));
  for (std::size_t i = 0; i < spheres.size(); ++i)
    spheres[i] = {{position.at(i, 0), position.at(i, 1), position.at(i, 2)}, radius.at(i)};
  return spheres;
}

py::dict statistics_of(const analysis::MapSummary& d) {
  return py::dict(
      py::arg("cdf") =
          py::dict(py::arg("effective_depth_um") = array_of(d.distribution.upper_edge, 1e6),
                   py::arg("cdf") = array_of(d.distribution.cumulative)),
      py::arg("psd") = py::dict(
          py::arg("frequency_per_mm") = array_of(d.spectrum.frequency, 1e-3),
          py::arg("total_um2_mm") = array_of(d.spectrum.total, io::psd_um2_mm_per_m3),
          py::arg("spreading_um2_mm") = array_of(d.spectrum.spreading, io::psd_um2_mm_per_m3),
          py::arg("transverse_um2_mm") = array_of(d.spectrum.transverse, io::psd_um2_mm_per_m3)));
}

}  // namespace spreadsim::python
