#include "dem/simulation_settings.hpp"

#include <variant>

#include "dem/contact_law.hpp"

namespace spreadsim::dem {

NeighbourSettings with_reach_of(const Material& material, NeighbourSettings settings) {
  const bool adhesive = std::visit([](auto law) { return decltype(law)::has_adhesion; },
                                   choose_contact_law(material));
  const AdhesionCutoff cutoff = adhesion_cutoff(material);
  settings.cutoff_relative = adhesive ? cutoff.relative : 0.0;
  settings.cutoff_absolute = adhesive ? cutoff.absolute : 0.0;
  return settings;
}

double shortest_periodic_length(const Material& material, const NeighbourSettings& settings,
                                double largest_radius) {
  return 3.0 * cell_size_for(largest_radius, with_reach_of(material, settings));
}

}  // namespace spreadsim::dem
