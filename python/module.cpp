// `import spreadsim`: scenarios, runs, studies and their results from Python, through the same
// C++ the spreadsim command runs.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "core/stop_signals.hpp"
#include "spreadsim/build_info.hpp"

namespace py = pybind11;

PYBIND11_MODULE(spreadsim, m) {
  m.doc() =
      "spreadsim: discrete element simulation of powder spreading, from Python.\n\n"
      "Scenario.load() reads a scenario as `spreadsim run` does and run() runs it into a folder;\n"
      "Run() and Study() read what a run or a study left there (metrics, thermo time series,\n"
      "particle states as numpy arrays, summaries); analyze() measures a layer (packing field,\n"
      "effective depth, CDF, PSD); powder.fit() and .sample() make size distributions;\n"
      "kinematics.equivalent() gives equivalent oscillations; xray.analyze() and .simulate() take\n"
      "layers through X-ray images and .fit_wavelength() fits C_f; actuator.force(), .reach(),\n"
      ".sample() and .fit() model the roller's actuator.\n"
      "Errors raise spreadsim.Error (RunFailed, Stopped) with the CLI's messages.";
  m.attr("__version__") = spreadsim::build_info::version;
  m.attr("commit") = spreadsim::build_info::commit();
  // The most derived last: pybind11 tries the translators newest first.
  auto& error = py::register_exception<spreadsim::Error>(m, "Error", PyExc_ValueError);
  error.attr("__doc__") =
      "Input spreadsim cannot use: a bad scenario, file or value (the CLI's exit status 1).";
  py::register_exception<spreadsim::RunFailed>(m, "RunFailed", error.ptr()).attr("__doc__") =
      "A run that started and went unstable; its work folder keeps the "
      "checkpoint (the CLI's exit status 3).";
  py::register_exception<spreadsim::Stopped>(m, "Stopped", error.ptr()).attr("__doc__") =
      "A run stopped by a signal after writing its checkpoint.";
  spreadsim::python::bind_scenario(m);
  spreadsim::python::bind_results(m);
  spreadsim::python::bind_analysis(m);
  auto powder =
      m.def_submodule("powder", "Powder size distributions: the log-normal fit, samples.");
  spreadsim::python::bind_powder(powder);
  auto kinematics = m.def_submodule(
      "kinematics", "Tool kinematics: oscillations equivalent to a counter-rotation.");
  spreadsim::python::bind_kinematics(kinematics);
  auto xray = m.def_submodule(
      "xray", "X-ray images of layers: analysis, simulation, the defect-wavelength fit.");
  spreadsim::python::bind_xray(xray);
  auto actuator = m.def_submodule(
      "actuator", "The roller's actuator: force per spring set, reach, sampling, sine fits.");
  spreadsim::python::bind_actuator(actuator);
}
