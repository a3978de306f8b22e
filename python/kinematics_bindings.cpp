// spreadsim.kinematics: the oscillations with the peak surface speed of a counter-rotation, as
// `spreadsim kinematics equivalent` gives them.
#include <pybind11/stl.h>

#include <numbers>
#include <optional>

#include "bindings.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "motion/equivalence.hpp"

namespace spreadsim::python {
namespace {

namespace py = pybind11;

void require_positive(const char* name, double value) {
  if (!(value > 0.0))
    throw Error(std::string(name) + ": must be positive, got " + format_number(value));
}

py::dict equivalent(double rpm, double diameter_mm, std::optional<double> amplitude_deg,
                    std::optional<double> amplitude_mm) {
  require_positive("rpm", rpm);
  require_positive("diameter_mm", diameter_mm);
  if (!amplitude_deg && !amplitude_mm) throw Error("give amplitude_deg, amplitude_mm or both");
  const double radius_m = 0.5 * diameter_mm * 1e-3;
  const double speed = motion::rpm_to_surface_speed(rpm, radius_m);
  py::dict result(py::arg("rpm") = rpm, py::arg("diameter_mm") = diameter_mm,
                  py::arg("surface_speed_m_s") = speed);
  if (amplitude_deg) {
    require_positive("amplitude_deg", *amplitude_deg);
    const double theta = *amplitude_deg * std::numbers::pi / 180.0;
    result["angular_oscillation"] =
        py::dict(py::arg("amplitude_deg") = *amplitude_deg,
                 py::arg("arc_mm") = motion::arc_length_amplitude(theta, radius_m) * 1e3,
                 py::arg("frequency_hz") = motion::angular_oscillation_frequency_for_surface_speed(
                     speed, theta, radius_m));
  }
  if (amplitude_mm) {
    require_positive("amplitude_mm", *amplitude_mm);
    result["transverse_oscillation"] =
        py::dict(py::arg("amplitude_mm") = *amplitude_mm,
                 py::arg("frequency_hz") =
                     motion::transverse_frequency_for_surface_speed(speed, *amplitude_mm * 1e-3));
  }
  return result;
}

}  // namespace

void bind_kinematics(py::module_& kinematics) {
  kinematics.def("equivalent", &equivalent, py::arg("rpm"), py::arg("diameter_mm") = 10.0,
                 py::arg("amplitude_deg") = py::none(), py::arg("amplitude_mm") = py::none(),
                 "The surface speed of a counter-rotation at `rpm` and the angular "
                 "(2 pi f theta0 R) and transverse (2 pi f u0) oscillations of the same peak "
                 "surface speed, for the amplitudes given: {rpm, diameter_mm, surface_speed_m_s, "
                 "angular_oscillation: {amplitude_deg, arc_mm, frequency_hz}, "
                 "transverse_oscillation: {amplitude_mm, frequency_hz}}.");
}

}  // namespace spreadsim::python
