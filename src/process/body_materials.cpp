#include "process/body_materials.hpp"

#include <optional>
#include <utility>

#include "process/scenario_sections.hpp"

namespace spreadsim::process {
namespace {

// One contact law per run: a body's material may change its values, not the law.
void require_the_powders_law(const ConfigSection& s, const dem::Material& m,
                             const dem::Material& powder) {
  const auto same = [&](const char* key, bool equal) {
    if (!equal)
      s.fail(key, "must be the powder's ([material]): a run has one contact law, set it there");
  };
  same("normal_model", m.normal_model == powder.normal_model);
  same("tangential_model", m.tangential_model == powder.tangential_model);
  same("rolling_model", m.rolling_model == powder.rolling_model);
  same("tension_cutoff", m.tension_cutoff == powder.tension_cutoff);
  same("adhesion_cutoff_relative", m.adhesion_cutoff_relative == powder.adhesion_cutoff_relative);
  same("adhesion_cutoff_m", m.adhesion_cutoff_m == powder.adhesion_cutoff_m);
  if (m.density_kg_m3 != powder.density_kg_m3)
    s.fail("density_kg_m3", "does not enter a body's contacts (its motion is prescribed); drop it");
}

std::string pair_partner(const ConfigSection& s, const BodyMaterials& bodies) {
  const toml::array* names = s.array("materials");
  if (!names || names->size() != 2 || !(*names)[0].is_string() || !(*names)[1].is_string())
    s.fail("materials", "must name two materials, e.g. [\"powder\", \"coating\"]");
  const std::string a = *(*names)[0].value<std::string>(), b = *(*names)[1].value<std::string>();
  if (a != kPowderMaterial && b != kPowderMaterial)
    s.fail("materials", "one of the two must be \"powder\": only the powder touches the bodies");
  const std::string partner = a == kPowderMaterial ? b : a;
  if (!bodies.materials.count(partner))
    s.fail("materials", "names '" + partner + "', which no [materials." + partner + "] defines");
  return partner;
}

dem::PairValues read_pair_values(const ConfigSection& s) {
  dem::PairValues v;
  const auto at_least = [&](const char* key, double low, std::optional<double>& out) {
    out = s.optional_number(key);
    if (out && !(*out >= low)) s.fail(key, low > 0.0 ? "must be positive" : "must not be negative");
  };
  at_least("normal_stiffness_n_m", 1e-300, v.normal_stiffness_n_m);
  at_least("friction", 0.0, v.friction);
  at_least("rolling_friction", 0.0, v.rolling_friction);
  at_least("surface_energy_j_m2", 0.0, v.surface_energy_j_m2);
  v.restitution = s.optional_number("restitution");
  if (v.restitution && !(*v.restitution >= 0.0 && *v.restitution <= 1.0))
    s.fail("restitution", "must be in [0, 1]");
  return v;
}

void insert_if(toml::table& t, const char* key, const std::optional<double>& value) {
  if (value) t.insert(key, *value);
}

}  // namespace

dem::ContactParameters BodyMaterials::contact(const dem::Material& powder,
                                              const std::string& name) const {
  const auto pair = pairs.find(name);
  return dem::derive_pair_parameters(powder, materials.at(name),
                                     pair == pairs.end() ? dem::PairValues{} : pair->second);
}

BodyMaterials read_body_materials(const ConfigSection& root, const dem::Material& powder) {
  BodyMaterials bodies;
  const ConfigSection materials = root.section("materials");
  if (const toml::table* table = materials.raw_table())
    for (const auto& [key, node] : *table) {
      const std::string name(key.str());
      if (name == kPowderMaterial)
        materials.fail(name, "is the name of [material], the powder's; choose another");
      if (!node.is_table()) materials.fail(name, "must be a table, [materials." + name + "]");
      const ConfigSection section = materials.section(name);
      const dem::Material m = read_material(section, powder);
      require_the_powders_law(section, m, powder);
      bodies.materials.emplace(name, m);
    }
  for (const ConfigSection& pair : root.table_array("material_pairs")) {
    const std::string partner = pair_partner(pair, bodies);
    if (!bodies.pairs.emplace(partner, read_pair_values(pair)).second)
      pair.fail("materials", "the pair of the powder and '" + partner + "' is set twice");
  }
  return bodies;
}

std::string read_material_name(const ConfigSection& s, const BodyMaterials& bodies) {
  if (!s.has("material")) return {};
  const std::string name = s.string("material", "");
  if (!bodies.materials.count(name)) {
    std::string known;
    for (const auto& [n, m] : bodies.materials) known += (known.empty() ? "" : ", ") + n;
    s.fail("material", "names '" + name + "', which no [materials." + name + "] defines" +
                           (known.empty() ? "" : " (defined: " + known + ")"));
  }
  for (const char* key : {"friction", "surface_energy_factor"})
    if (s.has(key))
      s.fail(key, "a body of its own material takes this from it; drop the key or the material");
  return name;
}

void insert_body_materials(toml::table& table, const BodyMaterials& bodies) {
  if (bodies.materials.empty()) return;
  toml::table materials;
  for (const auto& [name, m] : bodies.materials) materials.insert(name, material_table(m));
  table.insert("materials", std::move(materials));
  toml::array pairs;
  for (const auto& [name, v] : bodies.pairs) {
    toml::table pair{{"materials", toml::array{kPowderMaterial, name}}};
    insert_if(pair, "normal_stiffness_n_m", v.normal_stiffness_n_m);
    insert_if(pair, "restitution", v.restitution);
    insert_if(pair, "friction", v.friction);
    insert_if(pair, "rolling_friction", v.rolling_friction);
    insert_if(pair, "surface_energy_j_m2", v.surface_energy_j_m2);
    pairs.push_back(std::move(pair));
  }
  if (!pairs.empty()) table.insert("material_pairs", std::move(pairs));
}

}  // namespace spreadsim::process
