#pragma once
// The few compositions of the contact law a run can choose from (a std::variant visited once per
// force loop, never per contact).
#include <variant>

#include "dem/kernels/contact_law.hpp"
#include "dem/material.hpp"

namespace spreadsim::dem {

// Every composition a run can choose. Adding a role variant means adding its entries here.
using AnyContactLaw = std::variant<
    SpringDashpotLaw<true, CoulombRolling, DmtAdhesion>,
    SpringDashpotLaw<true, ViscousRolling, DmtAdhesion>,
    SpringDashpotLaw<true, NoRolling, DmtAdhesion>,
    SpringDashpotLaw<false, CoulombRolling, DmtAdhesion>,
    SpringDashpotLaw<false, ViscousRolling, DmtAdhesion>,
    SpringDashpotLaw<false, NoRolling, DmtAdhesion>,
    SpringDashpotLaw<true, CoulombRolling, NoAdhesion>,
    SpringDashpotLaw<true, ViscousRolling, NoAdhesion>,
    SpringDashpotLaw<true, NoRolling, NoAdhesion>,
    SpringDashpotLaw<false, CoulombRolling, NoAdhesion>,
    SpringDashpotLaw<false, ViscousRolling, NoAdhesion>,
    SpringDashpotLaw<false, NoRolling, NoAdhesion>>;

// Picks the composition for a material, once per run.
AnyContactLaw choose_contact_law(const Material& material);

}  // namespace spreadsim::dem
