// spreadsim.xray: the defect-wavelength fit lambda = C_f / (f A), as `spreadsim xray
// fit-wavelength` makes it.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <vector>

#include "bindings.hpp"
#include "core/error.hpp"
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

}  // namespace

void bind_xray(py::module_& xray) {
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
