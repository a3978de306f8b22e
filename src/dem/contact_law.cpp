#include "dem/contact_law.hpp"

namespace spreadsim::dem {
namespace {

template <template <typename, typename, typename> class Law, typename Tangential, typename Adhesion>
AnyContactLaw with_rolling(RollingModel rolling) {
  switch (rolling) {
    case RollingModel::coulomb:
      return Law<Tangential, CoulombRolling, Adhesion>{};
    case RollingModel::viscous:
      return Law<Tangential, ViscousRolling, Adhesion>{};
    case RollingModel::none:
      break;
  }
  return Law<Tangential, NoRolling, Adhesion>{};
}

template <template <typename, typename, typename> class Law, typename Tangential>
AnyContactLaw with_adhesion(const Material& m) {
  const bool adhesive = m.surface_energy_j_m2 > 0.0 && m.hamaker_j > 0.0;
  if (!adhesive) return with_rolling<Law, Tangential, NoAdhesion>(m.rolling_model);
  return m.surface_energy_scatter.enabled()
             ? with_rolling<Law, Tangential, ScatteredDmtAdhesion>(m.rolling_model)
             : with_rolling<Law, Tangential, DmtAdhesion>(m.rolling_model);
}

template <template <typename, typename, typename> class Law>
AnyContactLaw with_tangential(const Material& m) {
  return m.tangential_model == TangentialModel::mindlin ? with_adhesion<Law, MindlinTangential>(m)
                                                        : with_adhesion<Law, LinearTangential>(m);
}

}  // namespace

AnyContactLaw choose_contact_law(const Material& material) {
  return material.normal_model == NormalModel::hertz ? with_tangential<HertzLaw>(material)
                                                     : with_tangential<LinearLaw>(material);
}

}  // namespace spreadsim::dem
