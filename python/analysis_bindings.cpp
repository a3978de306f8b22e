// spreadsim.analyze(): the layer quality of a particle state, as `spreadsim analyze` measures it,
// with its maps as numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/grid_limit.hpp"
#include "analysis/layer_quality.hpp"
#include "analysis/layer_window.hpp"
#include "bindings.hpp"
#include "conversions.hpp"
#include "core/error.hpp"
#include "io/layer_report.hpp"
#include "io/particle_state.hpp"

namespace spreadsim::python {
namespace {

namespace py = pybind11;

py::dict analyze(const py::object& state, const std::vector<double>& window_mm,
                 double substrate_z_mm, std::optional<double> thickness_um,
                 double periodic_width_mm, double bin_um, double voxel_um, double pixel_um,
                 double coverage_threshold_um, double sector_deg,
                 const std::vector<double>& band_per_mm, bool hann) {
  analysis::LayerAnalysisSettings s;
  static_cast<analysis::MapStatisticsSettings&>(s) =
      analysis::statistics_settings(coverage_threshold_um, sector_deg, band_per_mm, hann);
  s.window = analysis::layer_window(window_mm, substrate_z_mm, periodic_width_mm);
  s.packing = {bin_um * 1e-6, voxel_um * 1e-6};
  s.pixel_m = pixel_um * 1e-6;
  if (thickness_um) s.layer_thickness_m = *thickness_um * 1e-6;
  analysis::require_grid_within_limit(s.window.length(), s.window.width(), s.pixel_m, "--pixel-um");
  analysis::require_grid_within_limit(s.window.length(), s.window.width(), s.packing.voxel_m,
                                      "--voxel-um");
  std::string name;
  const auto spheres = spheres_of(state, "analyze", name);
  analysis::require_particles_in(spheres, s.window, name);
  analysis::LayerQuality quality;
  {
    py::gil_scoped_release unlocked;
    quality = analysis::analyse_layer(spheres, s);
  }
  nlohmann::json metrics = io::layer_metrics(quality, s);
  metrics["particles"] = spheres.size();
  py::dict result = statistics_of(quality.depth);
  result["metrics"] = to_python(metrics);
  result["packing_field"] = map_array(quality.field.packing_fraction);
  result["bin_height_um"] = map_array(quality.field.bin_height, 1e6);
  result["effective_depth_um"] = map_array(quality.effective_depth, 1e6);
  result["top_surface_um"] = map_array(quality.top_surface, 1e6);
  result["packing_map"] = map_array(quality.packing_map);
  return result;
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("analyze", &analyze, py::arg("state"), py::arg("window_mm"),
        py::arg("substrate_z_mm") = 0.0, py::arg("thickness_um") = py::none(),
        py::arg("periodic_width_mm") = 0.0, py::arg("bin_um") = 100.0, py::arg("voxel_um") = 2.5,
        py::arg("pixel_um") = 10.0, py::arg("coverage_threshold_um") = 10.0,
        py::arg("sector_deg") = 15.0, py::arg("band_per_mm") = std::vector<double>{1.0, 10.0},
        py::arg("hann") = false,
        "The layer quality of a particle state, as `spreadsim analyze` measures it: `state` a "
        "file (CSV or .vtp) or a dict with 'position' (n, 3) and 'radius' (n,) in metres (e.g. "
        "Run.final_state), `window_mm` (x0, x1, y0, y1). Returns {'metrics': layer.json's "
        "numbers, 'packing_field', 'bin_height_um', 'effective_depth_um', 'top_surface_um', "
        "'packing_map': (ny, nx) arrays, rows along y; 'cdf': {effective_depth_um, cdf}; 'psd': "
        "{frequency_per_mm, total_um2_mm, spreading_um2_mm, transverse_um2_mm}}.");
}

}  // namespace spreadsim::python
