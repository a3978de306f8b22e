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

void write_mesh_vtp(const std::filesystem::path& file, const geometry::TriangleMesh& mesh) {
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot write");
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << mesh.vertices.size()
      << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << mesh.size() << "\">\n"
      << "      <Points>\n";
  write_vectors(out, "position", mesh.vertices);
  out << "      </Points>\n      <Polys>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : mesh.triangles) out << t[0] << " " << t[1] << " " << t[2] << "\n";
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 1; k <= mesh.size(); ++k) out << 3 * k << "\n";
  out << "        </DataArray>\n      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  if (!out) throw Error(file.string() + ": write failed");
}

FrameSeries::FrameSeries(std::filesystem::path folder) : folder_(std::move(folder)) {
  std::filesystem::create_directories(folder_ / "frames");
}

std::string FrameSeries::file_name(const std::string& series, std::size_t frame) const {
  char number[16];
  std::snprintf(number, sizeof number, "%06zu", frame);
  return "frames/" + series + "_" + number + ".vtp";
}

void FrameSeries::write(const dem::ParticleStore& particles, double time,
                        std::span<const geometry::TriangleMesh> bodies) {
  const std::size_t frame = times_.size();
  if (frame == 0)
    for (const auto& body : bodies) body_names_.push_back(body.name);
  if (bodies.size() != body_names_.size()) throw Error("frame series: the bodies changed between frames");
  write_vtp(folder_ / file_name("frame", frame), particles);
  for (std::size_t b = 0; b < bodies.size(); ++b) write_mesh_vtp(folder_ / file_name(body_names_[b], frame), bodies[b]);
  times_.push_back(time);
}

void FrameSeries::resume(std::vector<double> times, std::vector<std::string> body_names) {
  times_ = std::move(times);
  body_names_ = std::move(body_names);
}

void FrameSeries::finish() const {
  std::ofstream out(folder_ / "frames.pvd");
  out.precision(10);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (std::size_t frame = 0; frame < times_.size(); ++frame) {
    out << "    <DataSet timestep=\"" << times_[frame] << "\" part=\"0\" file=\"" << file_name("frame", frame) << "\"/>\n";
    for (std::size_t b = 0; b < body_names_.size(); ++b)
      out << "    <DataSet timestep=\"" << times_[frame] << "\" part=\"" << b + 1 << "\" file=\""
          << file_name(body_names_[b], frame) << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  if (!out) throw Error((folder_ / "frames.pvd").string() + ": write failed");
}

}  // namespace spreadsim::io
