#include "keys/key_reference.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <sstream>

#include "actuator/spring_sets.hpp"
#include "core/config.hpp"
#include "core/data_dir.hpp"
#include "core/error.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"
#include "keys/key_meanings.hpp"
#include "process/explicit_scenario.hpp"
#include "process/spreading_scenario.hpp"
#include "study/study_plan.hpp"

namespace spreadsim::keys {
namespace {

namespace fs = std::filesystem;

struct DocumentKind {
  const char* id;
  const char* title;
  const char* used_by;
};

constexpr DocumentKind kinds[] = {
    {"scenario", "Spreading scenarios",
     "`spreadsim run FILE` and the base of a study: a file with a `[spreading]` table"},
    {"explicit", "Explicit-particle scenarios",
     "`spreadsim run FILE`: particles from a CSV file, a box and plane walls"},
    {"study", "Study files", "`spreadsim study FILE`: a base scenario and the keys its cases vary"},
    {"spring-sets", "Actuator spring sets",
     "`spreadsim actuator force` and `reach`: the roller's springs and voice coil (default "
     "scenarios/actuator/spring_sets.toml)"},
};

// A path as a TOML literal string.
std::string literal(const fs::path& path) {
  return "'" + path.string() + "'";
}

// An STL tool for the probe that reads the stl tool's keys; removed when done.
class ProbeStl {
 public:
  ProbeStl()
      : path_(fs::temp_directory_path() /
              ("spreadsim-keys-" + std::to_string(::getpid()) + ".stl")) {
    geometry::write_stl_ascii(path_, geometry::make_blade(1e-3, 5e-3, 0.0, 1e-3));
  }
  ~ProbeStl() {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  ProbeStl(const ProbeStl&) = delete;
  ProbeStl& operator=(const ProbeStl&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

using Reader = std::function<void(ConfigDocument&)>;

// Each probe is a minimal file, so that every default the reader records is its own; together
// the probes take every branch that reads keys of its own (each tool shape, each axis form).
std::vector<KeyRead> reads_of(const Reader& reader, const std::vector<std::string>& probes) {
  const auto log = std::make_shared<KeyLog>();
  for (const std::string& text : probes) {
    ConfigDocument document = ConfigDocument::from_string(text, "probe");
    document.log_reads(log);
    reader(document);
  }
  return log->reads();
}

// A named material, and every key of a pair set for it.
constexpr const char* kMaterialsProbe =
    "[materials.'<name>']\n[[material_pairs]]\nmaterials = ['powder', '<name>']\n"
    "normal_stiffness_n_m = 1\nrestitution = 0.5\nfriction = 0.5\nrolling_friction = 0.05\n"
    "surface_energy_j_m2 = 1e-4\n";

// One motion term of each type, so that each type's keys are read, and the actuator's drive.
constexpr const char* kTermsProbe =
    "[spreading]\n[kinematics]\ntype = 'transverse_oscillation'\namplitude_mm = 0.087\n"
    "frequency_hz = 477\n[kinematics.actuator]\n"
    "[[kinematics.terms]]\ntype = 'counter_rotation'\nrpm = 100\n"
    "[[kinematics.terms]]\ntype = 'angular_oscillation'\namplitude_deg = 1\nrpm = 100\n"
    "[[kinematics.terms]]\ntype = 'transverse_oscillation'\namplitude_mm = 0.02\n"
    "frequency_hz = 100\n"
    "[[kinematics.terms]]\ntype = 'vertical_oscillation'\namplitude_um = 5\nfrequency_hz = 477\n"
    "body = 'plate'\n";

std::map<std::string, std::vector<KeyRead>> reads_by_document() {
  const ProbeStl stl;
  const fs::path scenarios = data_dir() / "scenarios";
  std::map<std::string, std::vector<KeyRead>> reads;
  reads["scenario"] =
      reads_of([](ConfigDocument& d) { process::read_spreading_scenario(d); },
               {"[spreading]", "[spreading]\n[tool]\ntype = 'blade'",
                "[spreading]\n[material]\nnormal_model = 'hertz'\nyoungs_modulus_pa = 1e9",
                "[spreading]\n[tool]\nmaterial = '<name>'\n[substrate]\nmaterial = '<name>'\n" +
                    std::string(kMaterialsProbe),
                "[spreading]\n[tool]\ntype = 'stl'\nstl_file = " + literal(stl.path()), kTermsProbe,
                "[spreading]\n[geometry]\nedge_height_um = 20\nedge_length_mm = 1\n",
                "[spreading]\n[material.surface_energy_scatter]\ndistribution = 'lognormal'\n",
                "[spreading]\n[tool]\nroughness_ra_um = 2.7\nroughness_correlation_um = 250\n"});
  const std::string explicit_probe =
      "[domain]\nmin_m = [0, 0, 0]\nmax_m = [0.96e-3, 0.48e-3, 1.2e-3]\n"
      "[simulation]\nduration_s = 1e-3\n[particles]\nfile = " +
      literal(scenarios / "drop_demo/particles.csv") +
      "\n[[walls]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 1]";
  reads["explicit"] =
      reads_of([](ConfigDocument& d) { process::read_explicit_scenario(d); },
               {explicit_probe,
                explicit_probe + "\n[material]\nnormal_model = 'hertz'\nyoungs_modulus_pa = 1e9",
                explicit_probe + "\nmaterial = '<name>'\n" + kMaterialsProbe,
                explicit_probe + "\n[material.surface_energy_scatter]\ndistribution = 'normal'"});
  reads["study"] =
      reads_of([](ConfigDocument& d) { study::read_study(d); },
               {"name = 'probe'\nbase = " + literal(scenarios / "study_demo/base.toml") +
                "\n[set]\n'powder.particles' = 100\n"
                "[[axis]]\nkey = 'kinematics.rpm'\nvalues = [250, 500]\n"
                "[[axis]]\nkey = 'spreading.traverse_velocity_mm_s'\nrange = {start = 10, stop = "
                "50, count = 3}\n"
                "[[case]]\n'kinematics.type' = 'counter_rotation'\n"
                "[[exclude]]\n'kinematics.rpm' = 250"});
  reads["spring-sets"] = reads_of(
      [](ConfigDocument& d) { actuator::read_actuator_design(d); },
      {"[oscillator]\nmoving_mass_g = 200\n"
       "[motor]\ncontinuous_force_n = 30\nintermittent_force_n = 90\nstroke_mm = 12\n"
       "[[spring_sets]]\nname = 'A'\npreload_mm = 0.25\n[[spring_sets.stack]]\nrate_n_mm = 1.6"});
  return reads;
}

bool holds(const char* documents, const std::string& id) {
  std::istringstream words(documents);
  for (std::string word; words >> word;)
    if (word == id) return true;
  return false;
}

// A named material's keys mean what [material]'s do.
constexpr const char* kNamedMaterial = "materials.<name>.";

const KeyMeaning* meaning_of(const std::string& document, const std::string& key) {
  if (key.rfind(kNamedMaterial, 0) == 0)
    return meaning_of(document, "material." + key.substr(std::string(kNamedMaterial).size()));
  for (const KeyMeaning& m : key_meanings())
    if (m.key == key && holds(m.documents, document)) return &m;
  return nullptr;
}

std::string shown_default(const KeyRead& read, const KeyMeaning* meaning) {
  if (read.key.rfind(kNamedMaterial, 0) == 0) return "the powder's";
  if (meaning && meaning->derived_default) return meaning->derived_default;
  if (read.required) return "required";
  return read.fallback.empty() ? "none" : read.fallback;
}

bool is_table(const KeyRead& read) {
  return read.type == "table" || read.type == "array of tables";
}

// The table a key sits in: "tool" for "tool.type", "" for a top-level key.
std::string parent_of(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

std::string without_brackets(std::string key) {
  for (auto at = key.find("[]"); at != std::string::npos; at = key.find("[]")) key.erase(at, 2);
  return key;
}

std::string heading_of(const KeyRead& table) {
  const std::string name = without_brackets(table.key);
  return table.type == "array of tables" ? "[[" + name + "]]" : "[" + name + "]";
}

std::string type_text(const KeyRead& read) {
  if (read.type == "choice") return "one of " + read.allowed;
  if (read.type == "integer") return "integer " + read.allowed;
  return read.type;
}

// A value the reader applies as code; a default in words (required, derived) as text.
std::string default_text(const KeyEntry& e) {
  return e.shown_default == e.read.fallback ? "`" + e.shown_default + "`" : e.shown_default;
}

std::string sentence(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text + ".";
}

// One table's heading, meaning and keys.
void write_table(std::ostream& out, const std::vector<KeyEntry>& entries, const KeyEntry* table) {
  // The keys of an array's tables are written "walls[].normal".
  const std::string name = !table                                  ? ""
                           : table->read.type == "array of tables" ? table->read.key + "[]"
                                                                   : table->read.key;
  out << "\n### " << (table ? "`" + heading_of(table->read) + "`" : std::string("Top level"))
      << "\n\n";
  if (table) out << sentence(table->meaning) << "\n\n";
  bool any = false;
  for (const KeyEntry& e : entries) {
    if (is_table(e.read) || parent_of(e.read.key) != name) continue;
    if (!any) out << "| key | type | unit | default | meaning |\n|---|---|---|---|---|\n";
    any = true;
    const std::string key = e.read.key.substr(name.empty() ? 0 : name.size() + 1);
    out << "| `" << key << "` | " << type_text(e.read) << " | " << e.unit << " | "
        << default_text(e) << " | " << e.meaning << " |\n";
  }
}

// The first part of a key without its brackets: "walls" for "walls[].normal".
std::string top_table_of(const std::string& key) {
  return without_brackets(key.substr(0, key.find('.')));
}

}  // namespace

KeyReference key_reference() {
  KeyReference reference;
  const auto reads = reads_by_document();
  for (const DocumentKind& kind : kinds)
    for (const KeyRead& read : reads.at(kind.id)) {
      const KeyMeaning* meaning = meaning_of(kind.id, read.key);
      if (!meaning) reference.unexplained.push_back(std::string(kind.id) + ": " + read.key);
      reference.entries.push_back({kind.id, read, unit_of(read.key),
                                   meaning ? meaning->meaning : "", shown_default(read, meaning)});
    }
  for (const KeyMeaning& m : key_meanings()) {
    std::istringstream words(m.documents);
    for (std::string id; words >> id;) {
      const auto& read = reads.count(id) ? reads.at(id) : std::vector<KeyRead>{};
      if (std::none_of(read.begin(), read.end(), [&](const KeyRead& r) { return r.key == m.key; }))
        reference.unused_meanings.push_back(id + ": " + m.key);
    }
  }
  return reference;
}

std::string unit_of(const std::string& key) {
  // Longest first: "traverse_velocity_mm_s" is in mm/s, not s.
  static const std::pair<const char*, const char*> suffixes[] = {
      {"_n_s_m", "N s/m"}, {"_kg_m3", "kg/m^3"}, {"_j_m2", "J/m^2"}, {"_mm_s", "mm/s"},
      {"_m_s2", "m/s^2"},  {"_n_mm", "N/mm"},    {"_n_m", "N/m"},    {"_m_s", "m/s"},
      {"_min", "min"},     {"_deg", "degree"},   {"_mm", "mm"},      {"_um", "um"},
      {"_hz", "Hz"},       {"_m", "m"},          {"_s", "s"},        {"_j", "J"},
      {"_g", "g"},         {"_n", "N"},          {"_pa", "Pa"}};
  const std::string name = key.substr(key.rfind('.') + 1);
  if (name == "rpm") return "rpm";
  for (const auto& [suffix, unit] : suffixes) {
    const std::string s = suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
      return unit;
  }
  return "";
}

std::string markdown(const KeyReference& reference, const std::string& section) {
  std::ostringstream out;
  const bool whole = section.empty();
  if (whole)
    out << "# Configuration keys\n\n"
           "Every key of every file spreadsim reads, as its readers ask for it: the type, unit and "
           "default\n"
           "are theirs. `spreadsim keys` prints this page and `spreadsim keys SECTION` one kind of "
           "file\n"
           "(`scenario`, `explicit`, `study`, `spring-sets`) or one table (`tool`); a test keeps "
           "the page\n"
           "equal to the command's output (regenerate it with `spreadsim keys > "
           "docs/reference/keys.md`).\n"
           "Units are in the key names. Any scenario may start from another with `extends = "
           "\"base.toml\"`\n"
           "and replace some of its values; `--set KEY=VALUE` and `--unset KEY` change a key on "
           "the command\n"
           "line.\n";
  bool found = false;
  for (const DocumentKind& kind : kinds) {
    std::vector<KeyEntry> entries;
    for (const KeyEntry& e : reference.entries)
      if (e.document == kind.id &&
          (whole || section == kind.id || top_table_of(e.read.key) == section))
        entries.push_back(e);
    if (entries.empty()) continue;
    found = true;
    out << (whole ? "\n" : "") << "## " << kind.title << "\n\n" << kind.used_by << ".\n";
    if (std::any_of(entries.begin(), entries.end(), [](const KeyEntry& e) {
          return parent_of(e.read.key).empty() && !is_table(e.read);
        }))
      write_table(out, entries, nullptr);
    for (const KeyEntry& e : entries)
      if (is_table(e.read)) write_table(out, entries, &e);
  }
  if (!found) {
    std::vector<std::string> tables;
    for (const KeyEntry& e : reference.entries)
      if (is_table(e.read) && parent_of(e.read.key).empty() &&
          std::find(tables.begin(), tables.end(), e.read.key) == tables.end())
        tables.push_back(e.read.key);
    std::string list;
    for (const std::string& t : tables) list += (list.empty() ? " " : ", ") + t;
    throw Error("no section '" + section +
                "': the kinds of file are scenario, explicit, study and spring-sets; the tables" +
                list);
  }
  return out.str();
}

}  // namespace spreadsim::keys
