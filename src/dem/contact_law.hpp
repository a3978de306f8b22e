#pragma once
// The compositions of the contact law a run can choose from (a std::variant visited once per
// force loop, never per contact).
#include <variant>

#include "dem/kernels/contact_law.hpp"
#include "dem/material.hpp"

namespace spreadsim::dem {

// Every rolling and adhesion role beside one normal and one tangential role.
template <template <typename, typename, typename> class Law, typename Tangential>
using EveryRollingAndAdhesion = std::variant<
    Law<Tangential, CoulombRolling, DmtAdhesion>, Law<Tangential, ViscousRolling, DmtAdhesion>,
    Law<Tangential, NoRolling, DmtAdhesion>, Law<Tangential, CoulombRolling, ScatteredDmtAdhesion>,
    Law<Tangential, ViscousRolling, ScatteredDmtAdhesion>,
    Law<Tangential, NoRolling, ScatteredDmtAdhesion>, Law<Tangential, CoulombRolling, NoAdhesion>,
    Law<Tangential, ViscousRolling, NoAdhesion>, Law<Tangential, NoRolling, NoAdhesion>>;

template <typename... Variants>
struct JoinedVariants;
template <typename... A, typename... B, typename... C, typename... D>
struct JoinedVariants<std::variant<A...>, std::variant<B...>, std::variant<C...>,
                      std::variant<D...>> {
  using type = std::variant<A..., B..., C..., D...>;
};

// Every composition a run can choose: each normal law with each tangential role, each rolling and
// each adhesion role. A new role needs its entries here and in choose_contact_law.
using AnyContactLaw = JoinedVariants<EveryRollingAndAdhesion<LinearLaw, LinearTangential>,
                                     EveryRollingAndAdhesion<LinearLaw, MindlinTangential>,
                                     EveryRollingAndAdhesion<HertzLaw, LinearTangential>,
                                     EveryRollingAndAdhesion<HertzLaw, MindlinTangential>>::type;

// Picks the composition for a material, once per run.
AnyContactLaw choose_contact_law(const Material& material);

}  // namespace spreadsim::dem
