#include "process/scenario_sections.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim::process {

void write_resolved_scenario(const std::filesystem::path& file, const toml::table& resolved) {
  std::ofstream out(file);
  out << "# Resolved scenario: every value spreadsim used, defaults filled in.\n"
      << resolved << "\n";
  if (!out) throw Error(file.string() + ": write failed");
}

nlohmann::json to_json(const toml::table& table) {
  std::stringstream text;
  text << toml::json_formatter{table};
  return nlohmann::json::parse(text.str());
}

std::int64_t steps_for(double duration, double time_step) {
  const double steps = std::ceil(duration / time_step - 1e-9);
  if (!(steps <= kMaxSteps))
    throw Error("a run of " + format_number(duration) +
                " s at simulation.time_step_s = " + format_number(time_step) + " s takes " +
                format_number(steps) + " steps, more than the " + format_number(kMaxSteps) +
                " any run can finish; check the time step and the durations");
  return static_cast<std::int64_t>(steps);
}

std::int64_t steps_between_frames(double frames_every_s, double time_step,
                                  std::int64_t total_steps) {
  const std::int64_t every =
      std::max<std::int64_t>(1, std::llround(std::min(frames_every_s / time_step, kMaxSteps)));
  const std::int64_t frames = total_steps / every + 1;
  if (frames > kMaxFrames)
    throw Error("output.frames_every_s = " + format_number(frames_every_s) + " s would write " +
                std::to_string(frames) + " frames, more than " + std::to_string(kMaxFrames) +
                "; write them less often");
  return every;
}

std::optional<double> optional_positive(const ConfigSection& s, const std::string& key,
                                        double unit) {
  const auto value = s.optional_number(key);
  if (!value) return std::nullopt;
  require(*value > 0.0, s, key, "must be positive");
  return *value * unit;
}

std::string read_final_state_csv(const ConfigSection& output, const std::string& fallback) {
  const std::string name = output.string("final_state_csv", fallback);
  const std::filesystem::path path(name);
  require(!name.empty() && path.filename() == name && name != "." && name != "..", output,
          "final_state_csv", "must be a plain file name inside the run folder");
  require(path.extension() == ".csv", output, "final_state_csv",
          "must end in .csv (it is a particle table)");
  // The tables of the layer report share the run folder.
  for (const char* own :
       {"packing_field.csv", "effective_depth.csv", "depth_cdf.csv", "depth_psd.csv"})
    require(name != own, output, "final_state_csv",
            "is the name of the run's own " + std::string(own) + "; choose another");
  return name;
}

dem::Material read_material(const ConfigSection& s, const dem::Material& defaults) {
  dem::Material m = defaults;
  m.surface_energy_scatter = {};
  m.normal_model = dem::normal_model_from_string(
      s.choice("normal_model", dem::to_string(defaults.normal_model), {"linear", "hertz"}));
  const dem::TangentialModel matching =
      m.normal_model == defaults.normal_model     ? defaults.tangential_model
      : m.normal_model == dem::NormalModel::hertz ? dem::TangentialModel::mindlin
                                                  : dem::TangentialModel::linear;
  m.tangential_model = dem::tangential_model_from_string(
      s.choice("tangential_model", dem::to_string(matching), {"linear", "mindlin"}));
  m.density_kg_m3 = s.number("density_kg_m3", m.density_kg_m3);
  require(m.density_kg_m3 > 0, s, "density_kg_m3", "must be positive");
  m.poisson_ratio = s.number("poisson_ratio", m.poisson_ratio);
  require(m.poisson_ratio > -1.0 && m.poisson_ratio <= 0.5, s, "poisson_ratio",
          "must be in (-1, 0.5]");
  if (dem::uses_youngs_modulus(m)) {
    m.youngs_modulus_pa = defaults.youngs_modulus_pa > 0.0
                              ? s.number("youngs_modulus_pa", defaults.youngs_modulus_pa)
                              : s.required_number("youngs_modulus_pa");
    require(m.youngs_modulus_pa > 0, s, "youngs_modulus_pa", "must be positive");
  }
  m.normal_stiffness_n_m = s.number("normal_stiffness_n_m", m.normal_stiffness_n_m);
  require(m.normal_stiffness_n_m > 0, s, "normal_stiffness_n_m", "must be positive");
  m.restitution = s.number("restitution", m.restitution);
  require(m.restitution >= 0.0 && m.restitution <= 1.0, s, "restitution", "must be in [0, 1]");
  require(m.restitution > 0.0 || m.normal_model == dem::NormalModel::linear, s, "restitution",
          "must be positive with normal_model = \"hertz\" (no finite Hertz dashpot stops a contact "
          "dead)");
  m.friction = s.number("friction", m.friction);
  require(m.friction >= 0.0, s, "friction", "must not be negative");
  m.rolling_friction = s.number("rolling_friction", m.rolling_friction);
  require(m.rolling_friction >= 0.0, s, "rolling_friction", "must not be negative");
  m.rolling_model = dem::rolling_model_from_string(
      s.choice("rolling_model", dem::to_string(m.rolling_model), {"coulomb", "viscous", "none"}));
  m.rolling_reference_speed_m_s =
      s.number("rolling_reference_speed_m_s", m.rolling_reference_speed_m_s);
  require(m.rolling_reference_speed_m_s > 0.0, s, "rolling_reference_speed_m_s",
          "must be positive");
  m.surface_energy_j_m2 = s.number("surface_energy_j_m2", m.surface_energy_j_m2);
  require(m.surface_energy_j_m2 >= 0.0, s, "surface_energy_j_m2", "must not be negative");
  m.hamaker_j = s.number("hamaker_j", m.hamaker_j);
  require(m.hamaker_j >= 0.0, s, "hamaker_j", "must not be negative");
  m.adhesion_cutoff_relative = s.number("adhesion_cutoff_relative", m.adhesion_cutoff_relative);
  require(m.adhesion_cutoff_relative >= 0.0, s, "adhesion_cutoff_relative", "must not be negative");
  m.adhesion_cutoff_m = s.number("adhesion_cutoff_m", m.adhesion_cutoff_m);
  require(m.adhesion_cutoff_m >= 0.0, s, "adhesion_cutoff_m", "must not be negative");
  m.tension_cutoff = s.boolean("tension_cutoff", m.tension_cutoff);
  return m;
}

dem::Material read_powder_material(const ConfigSection& s) {
  dem::Material m = read_material(s);
  if (!s.has("surface_energy_scatter")) return m;
  const ConfigSection t = s.section("surface_energy_scatter");
  dem::SurfaceEnergyScatter& scatter = m.surface_energy_scatter;
  scatter.distribution = dem::scatter_distribution_from_string(
      t.required_choice("distribution", {"lognormal", "normal", "none"}));
  scatter.cv = t.number("cv", scatter.cv);
  require(scatter.cv >= 0.0, t, "cv", "must not be negative");
  scatter.min_factor = t.number("min_factor", scatter.min_factor);
  require(scatter.min_factor > 0.0, t, "min_factor",
          "must be positive (a surface energy of zero or less is no adhesion, not a draw)");
  scatter.max_factor = t.number("max_factor", scatter.max_factor);
  require(scatter.max_factor > scatter.min_factor, t, "max_factor", "must exceed min_factor");
  scatter.seed = static_cast<std::uint64_t>(
      t.integer("seed", static_cast<long>(scatter.seed), 0, std::numeric_limits<long>::max()));
  return m;
}

toml::table material_table(const dem::Material& m) {
  toml::table table{{"normal_model", dem::to_string(m.normal_model)},
                    {"tangential_model", dem::to_string(m.tangential_model)},
                    {"density_kg_m3", m.density_kg_m3},
                    {"poisson_ratio", m.poisson_ratio},
                    {"normal_stiffness_n_m", m.normal_stiffness_n_m},
                    {"restitution", m.restitution},
                    {"friction", m.friction},
                    {"rolling_friction", m.rolling_friction},
                    {"rolling_model", dem::to_string(m.rolling_model)},
                    {"rolling_reference_speed_m_s", m.rolling_reference_speed_m_s},
                    {"surface_energy_j_m2", m.surface_energy_j_m2},
                    {"hamaker_j", m.hamaker_j},
                    {"adhesion_cutoff_relative", m.adhesion_cutoff_relative},
                    {"adhesion_cutoff_m", m.adhesion_cutoff_m},
                    {"tension_cutoff", m.tension_cutoff}};
  if (dem::uses_youngs_modulus(m)) table.insert("youngs_modulus_pa", m.youngs_modulus_pa);
  if (const dem::SurfaceEnergyScatter& s = m.surface_energy_scatter; s.enabled())
    table.insert("surface_energy_scatter",
                 toml::table{{"distribution", dem::to_string(s.distribution)},
                             {"cv", s.cv},
                             {"min_factor", s.min_factor},
                             {"max_factor", s.max_factor},
                             {"seed", static_cast<std::int64_t>(s.seed)}});
  return table;
}

}  // namespace spreadsim::process
