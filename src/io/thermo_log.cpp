#include "io/thermo_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"

namespace spreadsim::io {
namespace {

constexpr std::int64_t default_rows = 500;

std::string cell(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

double largest_speed(const dem::ParticleStore& p) {
  double fastest = 0.0;
  for (const Vec3& v : p.velocity) fastest = std::max(fastest, norm(v));
  return fastest;
}

// The time in the first cell of a data row, or NaN for a line that is not one.
double row_time(const std::string& line) {
  char* end = nullptr;
  const double t = std::strtod(line.c_str(), &end);
  return end != line.c_str() && *end == ',' ? t : std::nan("");
}

}  // namespace

std::string thermo_header(const std::vector<dem::MeshWall>& bodies) {
  std::string header =
      "time_s,stage,particles,contacts,kinetic_energy_j,rotational_energy_j,max_speed_m_s,"
      "neighbour_builds";
  for (const auto& body : bodies)
    for (const char* column :
         {"fx_n", "fy_n", "fz_n", "tx_nm", "ty_nm", "tz_nm", "x_m", "y_m", "z_m"})
      header += "," + body.name + "_" + column;
  return header;
}

ThermoLog::ThermoLog(const std::filesystem::path& file, std::ios::openmode mode)
    : file_(file), out_(file, mode) {
  if (!out_) throw Error(file.string() + ": cannot write");
}

ThermoLog ThermoLog::start(const std::filesystem::path& file,
                           const std::vector<dem::MeshWall>& bodies) {
  ThermoLog log(file, std::ios::trunc);
  log.out_ << thermo_header(bodies) << "\n" << std::flush;
  return log;
}

ThermoLog ThermoLog::resume(const std::filesystem::path& file,
                            const std::vector<dem::MeshWall>& bodies, double time_s) {
  const std::string header = thermo_header(bodies);
  std::ifstream in(file);
  std::string line, kept;
  if (!std::getline(in, line) || line != header) return start(file, bodies);
  kept = line + "\n";
  // Rows are written in time order; the last kept one is the checkpoint's own or before it.
  while (std::getline(in, line) && row_time(line) <= time_s) kept += line + "\n";
  in.close();
  ThermoLog log(file, std::ios::trunc);
  log.out_ << kept << std::flush;
  return log;
}

void ThermoLog::write(const dem::Simulation& simulation, const std::string& stage) {
  const dem::ParticleStore& p = simulation.particles();
  std::ostringstream row;
  row << cell(simulation.time()) << ',' << stage << ',' << p.size() << ','
      << simulation.touching_pairs() << ',' << cell(p.kinetic_energy()) << ','
      << cell(p.rotational_energy()) << ',' << cell(largest_speed(p)) << ','
      << simulation.counters().neighbour_builds;
  const auto& bodies = simulation.meshes();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const dem::BodyLoad& load = simulation.mesh_loads()[b];
    const Vec3 where = bodies[b].motion.at(simulation.time()).position;
    for (const double value : {load.force.x, load.force.y, load.force.z, load.torque.x,
                               load.torque.y, load.torque.z, where.x, where.y, where.z})
      row << ',' << cell(value);
  }
  out_ << row.str() << '\n' << std::flush;
  if (!out_) throw Error(file_.string() + ": write failed");
}

std::int64_t thermo_every_steps(const std::optional<double>& every_s, double time_step,
                                std::int64_t total_steps) {
  if (every_s) return std::max<std::int64_t>(1, std::llround(*every_s / time_step));
  return std::max<std::int64_t>(1, total_steps / default_rows);
}

}  // namespace spreadsim::io
