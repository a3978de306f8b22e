#pragma once
// What the bindings hand to Python and take from it: JSON records as dicts, maps, images and
// series as numpy arrays, and arrays back as images.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/map2d.hpp"
#include "analysis/map_statistics.hpp"
#include "analysis/sphere.hpp"
#include "xray/image.hpp"

namespace spreadsim::python {

// A record as the dict json.loads() makes of it: the same keys and values as the CLI's files.
pybind11::object to_python(const nlohmann::json& value);

// A map as an (ny, nx) array, y the rows, each value times `scale` (1e6: metres to um).
pybind11::array_t<double> map_array(const analysis::Map2D& map, double scale = 1.0);
// An image as a (height, width) array, row 0 at the top, as a TIFF holds it.
pybind11::array_t<double> image_array(const xray::Image& image);
pybind11::array_t<double> array_of(const std::vector<double>& values, double scale = 1.0);
// A 1-D array of numbers; errors name `what`.
std::vector<double> numbers_of(const pybind11::handle& array, const std::string& what);

// A depth map's statistics: {'cdf': {effective_depth_um, cdf}, 'psd': {frequency_per_mm,
// total_um2_mm, spreading_um2_mm, transverse_um2_mm}}, in the units of the CLI's tables.
pybind11::dict statistics_of(const analysis::MapSummary& depth);
// Spheres from a state file (CSV or .vtp), or from a dict of arrays 'position' (n, 3) and
// 'radius' (n,) in metres; `name` becomes what errors call them, `command` the caller.
std::vector<analysis::Sphere> spheres_of(const pybind11::object& state, const std::string& command,
                                         std::string& name);

}  // namespace spreadsim::python
