#pragma once
// The parts of the Python module, each binding one area of the C++ libraries.
#include <pybind11/pybind11.h>

namespace spreadsim::python {

// Scenario, run().
void bind_scenario(pybind11::module_& m);
// Run, Study: what a run or a study left in its folder.
void bind_results(pybind11::module_& m);
// analyze(): the layer quality of a particle state.
void bind_analysis(pybind11::module_& m);
// spreadsim.powder: the size distribution's fit and sample.
void bind_powder(pybind11::module_& powder);
// spreadsim.kinematics: kinematic equivalence.
void bind_kinematics(pybind11::module_& kinematics);
// spreadsim.xray: the defect-wavelength fit.
void bind_xray(pybind11::module_& xray);
// spreadsim.actuator: force, reach, sampling and sine fits of the roller's actuator.
void bind_actuator(pybind11::module_& actuator);

}  // namespace spreadsim::python
