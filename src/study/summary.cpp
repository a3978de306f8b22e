#include "study/summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>

#include "core/error.hpp"
#include "io/report_files.hpp"

namespace spreadsim::study {
namespace {

// Equivalent rpm of a spreading case's kinematic (DESIGN.md section 4): peak surface speed / R.
nlohmann::json equivalent_rpm(const nlohmann::json& scenario) {
  if (!scenario.contains("kinematics") || !scenario.contains("tool")) return nullptr;
  const auto& k = scenario["kinematics"];
  const double radius_mm = 0.5 * scenario["tool"].value("diameter_mm", 10.0);
  const std::string type = k.value("type", "none");
  const double to_rpm = 60.0 / (2.0 * std::numbers::pi);
  if (type == "counter_rotation") return k.value("rpm", 0.0);
  if (type == "angular_oscillation")
    return 2.0 * std::numbers::pi * k.value("frequency_hz", 0.0) * k.value("amplitude_deg", 0.0) *
           std::numbers::pi / 180.0 * to_rpm;
  if (type == "transverse_oscillation")
    return 2.0 * std::numbers::pi * k.value("frequency_hz", 0.0) * k.value("amplitude_mm", 0.0) /
           radius_mm * to_rpm;
  return 0.0;
}

}  // namespace

nlohmann::json motion_columns(const nlohmann::json& metrics) {
  const nlohmann::json scenario = metrics.value("scenario", nlohmann::json::object());
  if (!scenario.contains("kinematics")) return nlohmann::json::object();
  const auto& k = scenario["kinematics"];
  const std::string type = k.value("type", "none");
  nlohmann::json motion{{"kinematics_type", type}};
  if (type == "transverse_oscillation" || type == "angular_oscillation")
    motion["frequency_hz"] = k.value("frequency_hz", 0.0);
  if (type == "transverse_oscillation") {
    motion["amplitude_mm"] = k.value("amplitude_mm", 0.0);
    motion["amplitude_um"] = 1e3 * k.value("amplitude_mm", 0.0);
    // lambda = C_f / (f A) is the law of a transverse oscillation alone: a case with further
    // motion terms (a vertical vibration, say) gives the fit no wavelength.
    if (!k.contains("terms"))
      motion["wavelength_mm"] = metrics.value("psd_peak_wavelength_mm_total", nlohmann::json());
  }
  if (type == "angular_oscillation") motion["amplitude_deg"] = k.value("amplitude_deg", 0.0);
  if (type == "counter_rotation") motion["rpm"] = k.value("rpm", 0.0);
  if (scenario.contains("spreading"))
    motion["traverse_velocity_mm_s"] =
        scenario["spreading"].value("traverse_velocity_mm_s", nlohmann::json());
  return motion;
}

namespace {

// A TOML value for reading: strings without their quotes.
std::string plain(const std::string& toml_value) {
  const bool quoted = toml_value.size() >= 2 &&
                      (toml_value.front() == '"' || toml_value.front() == '\'') &&
                      toml_value.back() == toml_value.front();
  return quoted ? toml_value.substr(1, toml_value.size() - 2) : toml_value;
}

}  // namespace

std::vector<std::string> parameter_keys(const nlohmann::json& cases) {
  std::set<std::string> keys;
  for (const auto& c : cases) {
    const nlohmann::json parameters = c.value("parameters", nlohmann::json::object());
    for (const auto& [key, value] : parameters.items()) keys.insert(key);
  }
  return {keys.begin(), keys.end()};
}

nlohmann::json summarise(const StudyPlan& plan, const std::vector<StudyCase>& cases,
                         const CaseStore& store) {
  nlohmann::json rows = nlohmann::json::array();
  for (const StudyCase& c : cases) {
    nlohmann::json row{{"case", c.name}, {"index", c.index}, {"state", to_string(store.state(c))}};
    nlohmann::json parameters = nlohmann::json::object();
    for (const auto& [key, value] : c.overrides) parameters[key] = plain(value);
    row["parameters"] = parameters;
    if (row["state"] == "done") {
      const nlohmann::json metrics =
          nlohmann::json::parse(std::ifstream(store.run_folder(c) / "metrics.json"));
      for (const char* key : summary_metrics) row[key] = metrics.value(key, nlohmann::json());
      for (const char* key : summary_actuator)
        if (metrics.contains(key)) row[key] = metrics[key];
      row["equivalent_rpm"] = equivalent_rpm(metrics.value("scenario", nlohmann::json::object()));
      row.update(motion_columns(metrics));
    }
    rows.push_back(row);
  }
  return {{"study", plan.name}, {"base", plan.base_scenario.string()}, {"cases", rows}};
}

void write_summary(const nlohmann::json& summary, const CaseStore& store) {
  std::filesystem::create_directories(store.folder());
  io::write_json_file(store.folder() / "summary.json", summary);
  const auto& rows = summary["cases"];
  std::ofstream out(store.folder() / "summary.csv");
  out << "case,state";
  const std::vector<std::string> keys = parameter_keys(rows);
  for (const auto& key : keys) out << "," << io::csv_field(key);
  for (const char* key : summary_motion) out << "," << key;
  out << ",equivalent_rpm";
  for (const char* key : summary_metrics) out << "," << key;
  const bool driven = std::any_of(rows.begin(), rows.end(), [](const nlohmann::json& row) {
    return row.contains("actuator_target_amplitude_um");
  });
  if (driven)
    for (const char* key : summary_actuator) out << "," << key;
  out << "\n";
  const auto number = [](const nlohmann::json& value) {
    return value.is_number() ? value.dump() : std::string();
  };
  const auto cell = [&](const nlohmann::json& value) {
    return value.is_string() ? io::csv_field(value.get<std::string>()) : number(value);
  };
  for (const auto& row : rows) {
    out << row["case"].get<std::string>() << "," << row["state"].get<std::string>();
    const auto& parameters = row["parameters"];
    for (const auto& key : keys)
      out << ","
          << (parameters.contains(key) ? io::csv_field(parameters[key].get<std::string>())
                                       : std::string());
    for (const char* key : summary_motion) out << "," << cell(row.value(key, nlohmann::json()));
    out << "," << number(row.value("equivalent_rpm", nlohmann::json()));
    for (const char* key : summary_metrics) out << "," << number(row.value(key, nlohmann::json()));
    if (driven)
      for (const char* key : summary_actuator) out << "," << cell(row.value(key, nlohmann::json()));
    out << "\n";
  }
  if (!out) throw Error((store.folder() / "summary.csv").string() + ": write failed");
}

}  // namespace spreadsim::study
