#include "io/particle_table.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace spreadsim::io {
namespace {

constexpr std::array<const char*, 11> kColumns = {"id", "x",  "y",  "z",  "diameter", "vx",
                                                  "vy", "vz", "wx", "wy", "wz"};

std::vector<std::string> split(const std::string& line, bool csv) {
  std::vector<std::string> fields;
  if (csv) {
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) {
      field.erase(0, field.find_first_not_of(" \t\r"));
      field.erase(field.find_last_not_of(" \t\r") + 1);
      fields.push_back(field);
    }
  } else {
    std::stringstream stream(line);
    for (std::string field; stream >> field;) fields.push_back(field);
  }
  return fields;
}

// Ids beyond 2^53 are no longer exact in a double; the range check also keeps the cast defined.
std::int64_t particle_id(double value, const std::string& where) {
  constexpr double kLargestExactId = 9007199254740992.0;
  if (!(std::abs(value) <= kLargestExactId) || std::trunc(value) != value)
    throw Error(where + ": column 'id' must be an integer of at most 2^53 in magnitude");
  return static_cast<std::int64_t>(value);
}

// Column positions of the known names in a header; only the prefixes listed above are valid.
std::vector<int> header_columns(const std::vector<std::string>& names, const std::string& where) {
  std::vector<int> index(kColumns.size(), -1);
  for (std::size_t c = 0; c < names.size(); ++c) {
    const auto it = std::find(kColumns.begin(), kColumns.end(), names[c]);
    if (it == kColumns.end())
      throw Error(where + ": unknown column '" + names[c] +
                  "' (expected id,x,y,z,diameter[,vx,vy,vz][,wx,wy,wz])");
    if (index[it - kColumns.begin()] >= 0)
      throw Error(where + ": column '" + names[c] + "' appears twice");
    index[it - kColumns.begin()] = static_cast<int>(c);
  }
  for (int k = 0; k < 5; ++k)
    if (index[k] < 0) throw Error(where + ": missing column '" + kColumns[k] + "'");
  for (int group : {5, 8}) {
    const int present = (index[group] >= 0) + (index[group + 1] >= 0) + (index[group + 2] >= 0);
    if (present != 0 && present != 3)
      throw Error(where + ": columns " + kColumns[group] + "," + kColumns[group + 1] + "," +
                  kColumns[group + 2] + " must come together");
  }
  return index;
}

double parse_number(const std::string& text, const std::string& where, const char* column) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw Error(where + ": column '" + column + "': '" + text + "' is not a finite number");
  return value;
}

}  // namespace

std::vector<ParticleRecord> read_particle_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open particle file");
  std::string line;
  if (!std::getline(in, line)) throw Error(file.string() + ": empty particle file");
  const bool commented = !line.empty() && line[0] == '#';
  const bool csv = !commented;
  std::vector<std::string> names = split(commented ? line.substr(1) : line, csv);
  if (commented)  // a trailing remark such as "(SI units)" is not a column
    names.erase(std::find_if(names.begin(), names.end(),
                             [](const std::string& word) { return word.front() == '('; }),
                names.end());
  const std::vector<int> column = header_columns(names, file.string() + ":1");

  std::vector<ParticleRecord> records;
  std::set<std::int64_t> ids;
  for (long line_number = 2; std::getline(in, line); ++line_number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::string where = file.string() + ":" + std::to_string(line_number);
    const auto fields = split(line, csv);
    if (fields.size() != names.size())
      throw Error(where + ": expected " + std::to_string(names.size()) + " columns, found " +
                  std::to_string(fields.size()));
    std::array<double, 11> v{};
    for (std::size_t k = 0; k < kColumns.size(); ++k)
      if (column[k] >= 0) v[k] = parse_number(fields[column[k]], where, kColumns[k]);
    ParticleRecord r;
    r.id = particle_id(v[0], where);
    if (!ids.insert(r.id).second)
      throw Error(where + ": duplicate particle id " + std::to_string(r.id));
    r.position = {v[1], v[2], v[3]};
    r.diameter = v[4];
    if (!(r.diameter > 0.0)) throw Error(where + ": column 'diameter' must be positive");
    r.velocity = {v[5], v[6], v[7]};
    r.angular_velocity = {v[8], v[9], v[10]};
    records.push_back(r);
  }
  if (records.empty()) throw Error(file.string() + ": no particles in file");
  return records;
}

void write_particle_csv(const std::filesystem::path& file, const dem::ParticleStore& p) {
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot write");
  out << "id,x,y,z,diameter,vx,vy,vz,wx,wy,wz\n";
  // In id order, so the file does not depend on how the engine sorted its arrays.
  std::vector<std::size_t> by_id(p.size());
  for (std::size_t k = 0; k < by_id.size(); ++k) by_id[k] = k;
  std::sort(by_id.begin(), by_id.end(), [&](auto a, auto b) { return p.id[a] < p.id[b]; });
  char line[512];
  for (const std::size_t i : by_id) {
    const Vec3 &x = p.position[i], &v = p.velocity[i], &w = p.angular_velocity[i];
    std::snprintf(line, sizeof line,
                  "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                  static_cast<long long>(p.id[i]), x.x, x.y, x.z, 2.0 * p.radius[i], v.x, v.y, v.z,
                  w.x, w.y, w.z);
    out << line;
  }
  if (!out) throw Error(file.string() + ": write failed");
}

}  // namespace spreadsim::io
