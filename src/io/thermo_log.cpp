#include "io/thermo_log.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spreadsim::io {
namespace {

constexpr std::int64_t default_rows = 500;

double largest_speed(const dem::ParticleStore& p) {
  double fastest = 0.0;
  for (const Vec3& v : p.velocity) fastest = std::max(fastest, norm(v));
  return fastest;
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

ThermoLog ThermoLog::start(const std::filesystem::path& file,
                           const std::vector<dem::MeshWall>& bodies) {
  return ThermoLog(SeriesFile::start(file, thermo_header(bodies)));
}

ThermoLog ThermoLog::resume(const std::filesystem::path& file,
                            const std::vector<dem::MeshWall>& bodies, double time_s) {
  return ThermoLog(SeriesFile::resume(file, thermo_header(bodies), time_s));
}

void ThermoLog::write(const dem::Simulation& simulation, const std::string& stage) {
  const dem::ParticleStore& p = simulation.particles();
  std::ostringstream row;
  row << series_cell(simulation.time()) << ',' << stage << ',' << p.size() << ','
      << simulation.touching_pairs() << ',' << series_cell(p.kinetic_energy()) << ','
      << series_cell(p.rotational_energy()) << ',' << series_cell(largest_speed(p)) << ','
      << simulation.counters().neighbour_builds;
  const auto& bodies = simulation.meshes();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const dem::BodyLoad& load = simulation.mesh_loads()[b];
    const Vec3 where = bodies[b].motion.at(simulation.time()).position;
    for (const double value : {load.force.x, load.force.y, load.force.z, load.torque.x,
                               load.torque.y, load.torque.z, where.x, where.y, where.z})
      row << ',' << series_cell(value);
  }
  file_.append(row.str());
}

std::int64_t thermo_every_steps(const std::optional<double>& every_s, double time_step,
                                std::int64_t total_steps) {
  if (every_s) return std::max<std::int64_t>(1, std::llround(*every_s / time_step));
  return std::max<std::int64_t>(1, total_steps / default_rows);
}

}  // namespace spreadsim::io
