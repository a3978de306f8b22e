#pragma once
// Bodies of their own material: named materials ([materials.<name>]), the values set for a pair
// of the powder and one of them ([[material_pairs]]), and a body's `material` key. Without them
// a body is of the powder's material with its own friction and surface energy factor.
#include <map>
#include <string>

#include <toml++/toml.h>

#include "core/config.hpp"
#include "dem/material.hpp"

namespace spreadsim::process {

// The name the powder's [material] has in a pair.
inline constexpr const char* kPowderMaterial = "powder";

struct BodyMaterials {
  std::map<std::string, dem::Material> materials;  // by name
  std::map<std::string, dem::PairValues> pairs;    // the powder's pair with each, by its name
  // The constants of a contact between the powder and a body of material `name`.
  dem::ContactParameters contact(const dem::Material& powder, const std::string& name) const;
};

// [materials.<name>] (each key defaults to the powder's, and the contact law must be the
// powder's) and [[material_pairs]]; throws ConfigError naming the key.
BodyMaterials read_body_materials(const ConfigSection& root, const dem::Material& powder);
// `section.material` (empty when absent): a name in `materials`. A body of its own material takes
// its friction and adhesion from it, so `friction` and `surface_energy_factor` beside it are
// errors.
std::string read_material_name(const ConfigSection& section, const BodyMaterials& materials);
// Adds [materials] and [[material_pairs]] to a resolved scenario table (nothing when empty).
void insert_body_materials(toml::table& table, const BodyMaterials& materials);

}  // namespace spreadsim::process
