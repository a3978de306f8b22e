#include "io/vtk_writer.hpp"

#include <cstdio>
#include <fstream>

#include "core/error.hpp"

namespace spreadsim::io {
namespace {

void write_vectors(std::ofstream& out, const char* name, const std::vector<Vec3>& values) {
  out << "        <DataArray type=\"Float64\" Name=\"" << name
      << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  char line[96];
  for (const Vec3& v : values) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", v.x, v.y, v.z);
    out << line;
  }
  out << "        </DataArray>\n";
}

}  // namespace

void write_vtp(const std::filesystem::path& file, const dem::ParticleStore& p) {
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot write");
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << p.size()
      << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "      <Points>\n";
  write_vectors(out, "position", p.position);
  out << "      </Points>\n      <PointData Scalars=\"diameter\" Vectors=\"velocity\">\n"
      << "        <DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
  for (const auto id : p.id) out << id << "\n";
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Float64\" Name=\"diameter\" format=\"ascii\">\n";
  char line[32];
  for (const double r : p.radius) {
    std::snprintf(line, sizeof line, "%.9g\n", 2.0 * r);
    out << line;
  }
  out << "        </DataArray>\n";
  write_vectors(out, "velocity", p.velocity);
  write_vectors(out, "angular_velocity", p.angular_velocity);
  out << "      </PointData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  if (!out) throw Error(file.string() + ": write failed");
}

FrameSeries::FrameSeries(std::filesystem::path folder) : folder_(std::move(folder)) {
  std::filesystem::create_directories(folder_ / "frames");
}

void FrameSeries::write(const dem::ParticleStore& particles, double time) {
  char name[40];
  std::snprintf(name, sizeof name, "frames/frame_%06zu.vtp", frames_.size());
  write_vtp(folder_ / name, particles);
  frames_.emplace_back(time, name);
}

void FrameSeries::finish() const {
  std::ofstream out(folder_ / "frames.pvd");
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& [time, name] : frames_)
    out << "    <DataSet timestep=\"" << time << "\" part=\"0\" file=\"" << name << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  if (!out) throw Error((folder_ / "frames.pvd").string() + ": write failed");
}

}  // namespace spreadsim::io
