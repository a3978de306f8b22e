// spreadsim.xray: measured layers from their images (`spreadsim xray analyze`), the images a
// particle state would give (`xray simulate`), and the defect-wavelength fit lambda = C_f / (f A)
// (`xray fit-wavelength`).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "analysis/map_statistics.hpp"
#include "bindings.hpp"
#include "conversions.hpp"
#include "core/error.hpp"
#include "process/xray_image_analysis.hpp"
#include "process/xray_simulation.hpp"
#include "xray/tiff_image.hpp"
#include "xray/transmission.hpp"
#include "xray/wavelength_fit.hpp"

namespace spreadsim::python {
namespace {

namespace py = pybind11;

py::dict as_dict(const xray::WavelengthFit& fit) {
  return py::dict(py::arg("runs") = fit.runs, py::arg("c_f_mm_um_per_s") = fit.c_f_mm_um_per_s,
                  py::arg("c_f_std_error_mm_um_per_s") = fit.c_f_std_error_mm_um_per_s,
                  py::arg("c_f_m2_per_s") = fit.c_f_mm_um_per_s * 1e-9,
                  py::arg("r_squared") = fit.r_squared);
}

py::dict fit_arrays(const std::vector<double>& frequency_hz,
                    const std::vector<double>& amplitude_um,
                    const std::vector<double>& wavelength_mm) {
  if (frequency_hz.size() != amplitude_um.size() || frequency_hz.size() != wavelength_mm.size())
    throw Error(
        "fit_wavelength: frequency_hz, amplitude_um and wavelength_mm must be of one "
        "length");
  std::vector<xray::WavelengthRun> runs;
  for (std::size_t i = 0; i < frequency_hz.size(); ++i)
    runs.push_back({frequency_hz[i], amplitude_um[i], wavelength_mm[i], std::nullopt});
  return as_dict(xray::fit_wavelength(runs));
}

// The file's fit over every run, and one per traverse velocity of two runs or more.
py::dict fit_file(const std::filesystem::path& file) {
  const auto runs = xray::read_wavelength_runs(file);
  py::dict result = as_dict(xray::fit_wavelength(runs));
  py::list by_velocity;
  for (const auto& v : xray::fit_wavelength_by_velocity(runs)) {
    py::dict row = as_dict(v.fit);
    row["traverse_velocity_mm_s"] = v.traverse_velocity_mm_s;
    by_velocity.append(row);
  }
  result["by_traverse_velocity"] = by_velocity;
  return result;
}

// The conversion's keyword arguments, under the CLI's option names with '_' for '-'; anything
// else is an error naming the function and the keys it takes.
process::XrayConversionRequest conversion_of(const py::kwargs& options,
                                             const std::string& function) {
  process::XrayConversionRequest r;
  const std::set<std::string> keys{
      "energy_kev",    "calibration",     "spectrum",           "tube_kv",
      "anode",         "filters",         "energy_integrating", "detector_response",
      "density_kg_m3", "attenuation_csv", "composition_csv"};
  for (const auto& item : options) {
    const auto key = item.first.cast<std::string>();
    if (keys.count(key) == 0) {
      std::string accepted;
      for (const auto& k : keys) accepted += (accepted.empty() ? "" : ", ") + k;
      throw Error(function + ": unknown argument '" + key + "' (the conversion takes " + accepted +
                  ")");
    }
  }
  const auto text = [&](const char* key, std::string& into) {
    if (options.contains(key) && !options[key].is_none())
      into = py::str(options[key]).cast<std::string>();
  };
  const auto number = [&](const char* key, double& into) {
    if (options.contains(key) && !options[key].is_none()) into = options[key].cast<double>();
  };
  number("energy_kev", r.energy_kev);
  number("tube_kv", r.tube_kv);
  number("density_kg_m3", r.density_kg_m3);
  const std::pair<const char*, std::string*> files[] = {{"calibration", &r.calibration},
                                                        {"spectrum", &r.spectrum},
                                                        {"detector_response", &r.detector_response},
                                                        {"attenuation_csv", &r.attenuation_csv},
                                                        {"composition_csv", &r.composition_csv}};
  for (const auto& [key, into] : files) text(key, *into);
  text("anode", r.anode);
  if (options.contains("filters") && !options["filters"].is_none())
    r.filters = options["filters"].cast<std::vector<std::string>>();
  if (options.contains("energy_integrating") && !options["energy_integrating"].is_none())
    r.energy_integrating = options["energy_integrating"].cast<bool>();
  return r;
}

// A path to a TIFF, or its pages as an array: (height, width) for one, (pages, height, width)
// for a stack; row 0 at the top, as a TIFF holds it.
xray::Frame frame_of(const py::object& image, const std::string& role, xray::StackMode mode) {
  if (!py::isinstance<py::array>(image))
    return xray::load_frame(image.cast<std::filesystem::path>(), mode);
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(image);
  if (!array || (array.ndim() != 2 && array.ndim() != 3))
    throw Error(
        role + ": give a TIFF file or an array of shape (height, width) or (pages, height, width)");
  const std::size_t pages = array.ndim() == 3 ? array.shape(0) : 1;
  const std::size_t height = array.shape(array.ndim() - 2), width = array.shape(array.ndim() - 1);
  std::vector<xray::Image> images(pages, xray::Image(width, height));
  const double* values = array.data();
  for (auto& page : images) {
    std::copy(values, values + page.size(), page.values.begin());
    values += page.size();
  }
  xray::Frame frame = xray::frame_of("the " + role + " array", images, mode);
  frame.in_memory = true;
  return frame;
}

py::dict analyze(const py::object& powder, const py::object& bare, const py::object& dark,
                 double nominal_thickness_um, std::optional<double> pixel_um,
                 const std::optional<std::vector<std::size_t>>& roi,
                 const std::string& spreading_axis, const std::string& stack,
                 double transmission_floor, double coverage_threshold_um, double sector_deg,
                 const std::vector<double>& band_per_mm, bool hann, const py::kwargs& options) {
  process::XrayImageOptions o;
  o.pixel_um = pixel_um.value_or(0.0);
  if (pixel_um && !(*pixel_um > 0.0)) throw Error("pixel_um: must be positive");
  if (!pixel_um && py::isinstance<py::array>(powder))
    throw Error("xray.analyze: an array carries no pixel size: give pixel_um");
  o.roi = roi.value_or(std::vector<std::size_t>{});
  o.spreading_axis = spreading_axis;
  o.stack = stack;
  o.transmission_floor = transmission_floor;
  o.statistics =
      analysis::statistics_settings(coverage_threshold_um, sector_deg, band_per_mm, hann);
  const auto conversion =
      process::resolve_conversion(conversion_of(options, "xray.analyze"), "analyze");
  const xray::StackMode mode = process::stack_mode(stack);
  const auto exposures = xray::exposures_of(
      frame_of(powder, "powder", mode), frame_of(bare, "bare", mode),
      dark.is_none() ? std::nullopt
                     : std::optional<xray::Frame>(frame_of(dark, "dark", xray::StackMode::mean)),
      mode);
  process::AnalyzedImage image;
  {
    py::gil_scoped_release unlocked;
    image = process::analyse_exposures(exposures, nominal_thickness_um, o, conversion);
  }
  process::warn_about_clamps(image, exposures.powder.file.string(), "analyze");
  py::dict result = statistics_of(image.layer.depth);
  result["metrics"] = to_python(image.metrics);
  result["transmission"] = map_array(image.layer.transmission);
  result["effective_depth_um"] = map_array(image.layer.effective_depth, 1e6);
  return result;
}

py::dict simulate(const py::object& state, const std::vector<double>& window_mm,
                  double substrate_z_mm, double periodic_width_mm, double pixel_um,
                  double bare_counts, double dark_counts, bool photon_noise,
                  double read_noise_counts, std::uint64_t seed, const py::kwargs& options) {
  process::XraySimulationRequest r;
  r.window_mm = window_mm;
  r.substrate_z_mm = substrate_z_mm;
  r.periodic_width_mm = periodic_width_mm;
  if (!(pixel_um > 0.0)) throw Error("pixel_um: must be positive");
  r.pixel_um = pixel_um;
  r.detector = {bare_counts, dark_counts, photon_noise, read_noise_counts, seed};
  r.conversion = conversion_of(options, "xray.simulate");
  std::string name;
  const auto spheres = spheres_of(state, "xray.simulate", name);
  process::XraySimulation s;
  {
    py::gil_scoped_release unlocked;
    s = process::simulate_xray_images(spheres, r, "simulate");
  }
  analysis::Map2D depth_um = s.effective_depth;
  for (double& v : depth_um.values) v *= 1e6;
  return py::dict(
      py::arg("metrics") = to_python(s.record), py::arg("powder") = image_array(s.images.powder),
      py::arg("bare") = image_array(s.images.bare), py::arg("dark") = image_array(s.images.dark),
      py::arg("effective_depth_true_um") = image_array(xray::to_image(depth_um)));
}

py::dict read_tiff(const std::filesystem::path& file) {
  const auto pages = xray::read_tiff(file);
  const std::size_t height = pages.front().height, width = pages.front().width;
  for (std::size_t k = 1; k < pages.size(); ++k)
    if (pages[k].height != height || pages[k].width != width)
      throw Error(file.string() + ": page " + std::to_string(k + 1) +
                  " differs in size from page 1");
  py::array_t<double> array({pages.size(), height, width});
  double* out = array.mutable_data();
  for (const auto& page : pages) out = std::copy(page.values.begin(), page.values.end(), out);
  const auto pixel_m = pages.front().pixel_m;
  return py::dict(py::arg("pages") = array,
                  py::arg("pixel_um") = pixel_m ? py::cast(*pixel_m * 1e6) : py::none());
}

}  // namespace

void bind_xray(py::module_& xray) {
  xray.def("analyze", &analyze, py::arg("powder"), py::arg("bare"), py::arg("dark") = py::none(),
           py::kw_only(), py::arg("nominal_thickness_um"), py::arg("pixel_um") = py::none(),
           py::arg("roi") = py::none(), py::arg("spreading_axis") = "x", py::arg("stack") = "mean",
           py::arg("transmission_floor") = 1e-3, py::arg("coverage_threshold_um") = 10.0,
           py::arg("sector_deg") = 15.0, py::arg("band_per_mm") = std::vector<double>{1.0, 10.0},
           py::arg("hann") = false,
           "A measured layer from its X-ray images, as `spreadsim xray analyze` analyses it. "
           "`powder`, `bare` and `dark` (optional): TIFF files, or arrays (height, width) or "
           "(pages, height, width), row 0 at the top. The conversion to effective depth comes "
           "as keywords named as the CLI's options: energy_kev=, calibration=, spectrum= or "
           "tube_kv= (one of them), with anode=, filters=[...], energy_integrating=, "
           "detector_response=, density_kg_m3=, attenuation_csv=, composition_csv=. "
           "`pixel_um` is required for arrays (a TIFF's resolution tags give it otherwise); "
           "`roi` (x0, y0, x1, y1) in image pixels. Returns {'metrics': xray.json's numbers, "
           "'transmission', 'effective_depth_um': (ny, nx) arrays in the analysis orientation "
           "(rows along y, spreading along x), 'cdf': {effective_depth_um, cdf}, 'psd': "
           "{frequency_per_mm, total_um2_mm, spreading_um2_mm, transverse_um2_mm}}.");
  xray.def("simulate", &simulate, py::arg("state"), py::arg("window_mm"), py::kw_only(),
           py::arg("substrate_z_mm") = 0.0, py::arg("periodic_width_mm") = 0.0,
           py::arg("pixel_um") = 10.0, py::arg("bare_counts") = 20000.0,
           py::arg("dark_counts") = 0.0, py::arg("photon_noise") = false,
           py::arg("read_noise_counts") = 0.0, py::arg("seed") = 1,
           "The X-ray images a particle state would give, as `spreadsim xray simulate` makes "
           "them: `state` a file (CSV or .vtp) or a dict with 'position' (n, 3) and 'radius' "
           "(n,) in metres, `window_mm` (x0, x1, y0, y1), the conversion as keywords (see "
           "analyze). Returns {'metrics': simulate.json's numbers, 'powder', 'bare', 'dark': "
           "detector counts (height, width) as the TIFFs hold them (spreading along image x), "
           "'effective_depth_true_um': the chord map they were made from, the same way up}; "
           "analyze(r['powder'], r['bare'], r['dark'], pixel_um=..., ...) takes them back.");
  xray.def("read_tiff", &read_tiff, py::arg("path"),
           "A TIFF as spreadsim reads it: {'pages': (pages, height, width) array of its "
           "samples, row 0 at the top; 'pixel_um': the pixel size its resolution tags give, or "
           "None}.");
  xray.def("fit_wavelength", &fit_arrays, py::arg("frequency_hz"), py::arg("amplitude_um"),
           py::arg("wavelength_mm"),
           "Least squares of wavelength_mm = C_f / (frequency_hz * amplitude_um) over the runs "
           "(sequences of one length, two runs or more): {runs, c_f_mm_um_per_s, "
           "c_f_std_error_mm_um_per_s, c_f_m2_per_s, r_squared}.");
  xray.def("fit_wavelength_file", &fit_file, py::arg("path"),
           "The fit of a CSV's runs (columns frequency_hz, amplitude_um, wavelength_mm, "
           "optionally traverse_velocity_mm_s; a study's or an image set's summary.csv), as "
           "`spreadsim xray fit-wavelength` prints it, and 'by_traverse_velocity': a fit per "
           "velocity of two runs or more.");
}

}  // namespace spreadsim::python
