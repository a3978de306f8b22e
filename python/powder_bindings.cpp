// spreadsim.powder: the log-normal size distribution fitted to D10/D50/D90 and the truncated
// sample drawn from it, as `spreadsim powder fit` makes them.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <limits>
#include <string>

#include "bindings.hpp"
#include "core/error.hpp"
#include "powder/size_distribution.hpp"

namespace spreadsim::python {
namespace {

namespace py = pybind11;
constexpr double um = 1e-6;

powder::PercentileBasis basis_of(const std::string& name) {
  if (name == "number") return powder::PercentileBasis::number;
  if (name == "volume") return powder::PercentileBasis::volume;
  throw Error("basis: expected 'number' or 'volume', got '" + name + "'");
}

py::dict fit(double d10_um, double d50_um, double d90_um, const std::string& basis_name) {
  const auto basis = basis_of(basis_name);
  const auto result = powder::fit_d10_d50_d90(d10_um * um, d50_um * um, d90_um * um, basis);
  const auto& d = result.distribution;
  py::dict percentiles;
  for (const auto& point : result.given)
    percentiles[py::str(powder::percentile_name(point.fraction))] =
        py::dict(py::arg("given_um") = point.diameter_m / um,
                 py::arg("fitted_um") = powder::percentile_m(d, point.fraction, basis) / um);
  return py::dict(
      py::arg("sigma_ln") = d.sigma_ln,
      py::arg("median_number_um") = powder::median_m(d, powder::PercentileBasis::number) / um,
      py::arg("median_volume_um") = powder::median_m(d, powder::PercentileBasis::volume) / um,
      py::arg("basis") = basis_name, py::arg("residual_rms_ln") = result.residual_rms_ln(),
      py::arg("percentiles") = percentiles);
}

py::array_t<double> sample(std::size_t count, double median_number_um, double sigma_ln,
                           double cutoff_um, double min_um, std::uint64_t seed) {
  if (!(min_um >= 0.0) || !(cutoff_um > min_um))
    throw Error("sample: expected 0 <= min_um < cutoff_um");
  powder::DiameterSampler sampler({median_number_um * um, sigma_ln}, min_um * um, cutoff_um * um,
                                  seed);
  const auto diameters_m = sampler.sample(count);
  py::array_t<double> diameters_um(diameters_m.size());
  for (std::size_t i = 0; i < diameters_m.size(); ++i)
    diameters_um.mutable_at(i) = diameters_m[i] / um;
  return diameters_um;
}

}  // namespace

void bind_powder(py::module_& powder) {
  powder.def("fit", &fit, py::arg("d10_um"), py::arg("d50_um"), py::arg("d90_um"),
             py::arg("basis") = "number",
             "The log-normal fitted to D10, D50 and D90 of a number- or volume-based "
             "distribution (least squares in ln D): {sigma_ln, median_number_um, "
             "median_volume_um, basis, residual_rms_ln, percentiles: {'D10': {given_um, "
             "fitted_um}, ...}}, as `spreadsim powder fit` prints it.");
  powder.def("sample", &sample, py::arg("count"), py::arg("median_number_um"), py::arg("sigma_ln"),
             py::arg("cutoff_um"), py::arg("min_um") = 0.0, py::arg("seed") = 1,
             "`count` diameters [um] drawn from the log-normal (number-basis median and sigma), "
             "draws outside [min_um, cutoff_um] drawn again, never clamped; the same seed gives "
             "the diameters `spreadsim powder fit --sample N --seed S --out FILE` writes.");
}

}  // namespace spreadsim::python
