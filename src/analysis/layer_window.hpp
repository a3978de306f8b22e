#pragma once
// The evaluation window of a particle state as the commands and the Python module take it
// (--window-mm x0,x1,y0,y1, --substrate-z-mm, --periodic-width-mm), and the check that the
// state has particles in it.
#include <string>
#include <vector>

#include "analysis/sphere.hpp"

namespace spreadsim::analysis {

// Throws spreadsim::Error for other than four values or an empty or inverted window.
LayerWindow layer_window(const std::vector<double>& window_mm, double substrate_z_mm,
                         double periodic_width_mm);

// A window no particle centre lies in is a mistake (often metres given for millimetres), not a
// layer of packing fraction 0: throws naming the state and where its particles are.
void require_particles_in(const std::vector<Sphere>& spheres, const LayerWindow& w,
                          const std::string& state);

}  // namespace spreadsim::analysis
