#include "dem/contact_law.hpp"

namespace spreadsim::dem {
namespace {

template <bool TensionCutoff, typename Adhesion>
AnyContactLaw with_rolling(RollingModel rolling) {
  switch (rolling) {
    case RollingModel::coulomb: return SpringDashpotLaw<TensionCutoff, CoulombRolling, Adhesion>{};
    case RollingModel::viscous: return SpringDashpotLaw<TensionCutoff, ViscousRolling, Adhesion>{};
    case RollingModel::none: break;
  }
  return SpringDashpotLaw<TensionCutoff, NoRolling, Adhesion>{};
}

template <bool TensionCutoff>
AnyContactLaw with_cutoff(const Material& m) {
  const bool adhesive = m.surface_energy_j_m2 > 0.0 && m.hamaker_j > 0.0;
  return adhesive ? with_rolling<TensionCutoff, DmtAdhesion>(m.rolling_model)
                  : with_rolling<TensionCutoff, NoAdhesion>(m.rolling_model);
}

}  // namespace

AnyContactLaw choose_contact_law(const Material& material) {
  return material.tension_cutoff ? with_cutoff<true>(material) : with_cutoff<false>(material);
}

}  // namespace spreadsim::dem
