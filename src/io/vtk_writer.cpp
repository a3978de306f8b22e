#include "io/vtk_writer.hpp"

#include <cstdio>
#include <fstream>
#include <limits>
#include <numeric>

#include "core/error.hpp"
#include "io/vtk_xml.hpp"

namespace spreadsim::io {
namespace {

// Cells of one vertex each, or of the mesh's triangles: connectivity and offsets.
std::vector<VtkArray> vertex_cells(std::size_t count) {
  std::vector<std::int32_t> connectivity(count), offsets(count);
  std::iota(connectivity.begin(), connectivity.end(), 0);
  std::iota(offsets.begin(), offsets.end(), 1);
  return {vtk_array("connectivity", connectivity), vtk_array("offsets", offsets)};
}

std::vector<VtkArray> triangle_cells(const geometry::TriangleMesh& mesh) {
  std::vector<std::int32_t> connectivity, offsets;
  for (const auto& t : mesh.triangles) {
    for (const std::uint32_t v : t) connectivity.push_back(static_cast<std::int32_t>(v));
    offsets.push_back(static_cast<std::int32_t>(connectivity.size()));
  }
  return {vtk_array("connectivity", connectivity), vtk_array("offsets", offsets)};
}

}  // namespace

void write_vtp(const std::filesystem::path& file, const dem::ParticleStore& p,
               std::span<const std::uint16_t> contacts) {
  if (p.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error(file.string() + ": too many particles for one VTK frame");
  if (contacts.size() != p.size())
    throw Error(file.string() + ": " + std::to_string(contacts.size()) + " contact counts for " +
                std::to_string(p.size()) + " particles");
  std::vector<float> radius(p.radius.begin(), p.radius.end());
  const std::vector<std::uint16_t> touching(contacts.begin(), contacts.end());
  VtkPolyData d;
  d.points = d.verts = p.size();
  d.position = vtk_vectors<float>("position", p.position);
  d.point_data = {vtk_array("radius", radius),
                  vtk_array("id", p.id),
                  vtk_vectors<float>("velocity", p.velocity),
                  vtk_vectors<float>("angular_velocity", p.angular_velocity),
                  vtk_vectors<float>("force", p.force),
                  vtk_array("contacts", touching)};
  d.active_scalars = "radius";
  d.active_vectors = "velocity";
  d.cells = vertex_cells(p.size());
  write_vtk_polydata(file, d);
}

void write_mesh_vtp(const std::filesystem::path& file, const geometry::TriangleMesh& mesh) {
  VtkPolyData d;
  d.points = mesh.vertices.size();
  d.polys = mesh.size();
  d.position = vtk_vectors<double>("position", mesh.vertices);
  d.cells = triangle_cells(mesh);
  write_vtk_polydata(file, d);
}

FrameSeries::FrameSeries(std::filesystem::path folder) : folder_(std::move(folder)) {
  std::filesystem::create_directories(folder_ / "frames");
}

std::string FrameSeries::file_name(const std::string& series, std::size_t frame) const {
  char number[16];
  std::snprintf(number, sizeof number, "%06zu", frame);
  return "frames/" + series + "_" + number + ".vtp";
}

void FrameSeries::write(const dem::ParticleStore& particles,
                        std::span<const std::uint16_t> contacts, double time,
                        std::span<const geometry::TriangleMesh> surfaces) {
  const std::size_t frame = times_.size();
  if (frame == 0)
    for (const auto& surface : surfaces) surface_names_.push_back(surface.name);
  if (surfaces.size() != surface_names_.size())
    throw Error("frame series: the surfaces changed between frames");
  write_vtp(folder_ / file_name(particle_series, frame), particles, contacts);
  for (std::size_t s = 0; s < surfaces.size(); ++s)
    write_mesh_vtp(folder_ / file_name(surface_names_[s], frame), surfaces[s]);
  times_.push_back(time);
}

void FrameSeries::resume(std::vector<double> times, std::vector<std::string> surface_names) {
  times_ = std::move(times);
  surface_names_ = std::move(surface_names);
}

void FrameSeries::write_collection(const std::string& series) const {
  const std::filesystem::path file = folder_ / (series + ".pvd");
  std::ofstream out(file);
  out.precision(10);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (std::size_t frame = 0; frame < times_.size(); ++frame)
    out << "    <DataSet timestep=\"" << times_[frame] << "\" file=\"" << file_name(series, frame)
        << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  if (!out) throw Error(file.string() + ": write failed");
}

void FrameSeries::finish() const {
  write_collection(particle_series);
  for (const std::string& surface : surface_names_) write_collection(surface);
}

}  // namespace spreadsim::io
