#include "geometry/stl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace spreadsim::geometry {
namespace {

// Collects triangles as they are read, each with its own three corners; take() gives identical
// corners one shared vertex.
class MeshBuilder {
 public:
  explicit MeshBuilder(std::string name) { soup_.name = std::move(name); }
  void add(const std::array<Vec3, 3>& corners) {
    const auto first = static_cast<std::uint32_t>(soup_.vertices.size());
    soup_.vertices.insert(soup_.vertices.end(), corners.begin(), corners.end());
    soup_.triangles.push_back({first, first + 1, first + 2});
  }
  TriangleMesh take() const { return with_shared_corners(soup_); }

 private:
  TriangleMesh soup_;
};

std::uint32_t binary_triangle_count(const std::string& bytes) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  return count;
}

bool looks_binary(const std::string& bytes) {
  return bytes.size() >= 84 && bytes.size() == 84 + 50ull * binary_triangle_count(bytes);
}

// ASCII STL is text; the floats of a binary file almost always hold bytes no text has. A binary
// header may itself begin with "solid", so the first word alone cannot tell the two apart.
bool is_text(const std::string& bytes) {
  return std::none_of(bytes.begin(), bytes.end(), [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return b < 0x09 || (b > 0x0d && b < 0x20) || b == 0x7f;
  });
}

void require_usable(const TriangleMesh& mesh, const std::string& file) {
  if (mesh.triangles.empty()) throw Error(file + ": the STL holds no triangles");
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3& p = mesh.vertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(file + ": vertex " + std::to_string(v + 1) +
                  " has a coordinate that is not finite");
  }
  if (!(mesh.area() > 0.0)) throw Error(file + ": every triangle of the STL has zero area");
}

TriangleMesh read_binary(const std::string& bytes, const std::string& file, double scale) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  MeshBuilder builder(std::filesystem::path(file).stem().string());
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + 84 + 50ull * t + 12;  // skip the stored normal
    std::array<Vec3, 3> corners;
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, record + 12 * k, 12);
      corners[k] = {scale * xyz[0], scale * xyz[1], scale * xyz[2]};
    }
    builder.add(corners);
  }
  return builder.take();
}

TriangleMesh read_ascii(const std::string& bytes, const std::string& file, double scale) {
  std::istringstream in(bytes);
  std::string line, word;
  MeshBuilder builder(std::filesystem::path(file).stem().string());
  std::array<Vec3, 3> corners;
  int corner = 0;
  long line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream fields(line);
    if (!(fields >> word) || word != "vertex") {
      if (word == "endfacet" && corner != 3)
        throw Error(file + ":" + std::to_string(line_number) + ": facet without three vertices");
      if (word == "facet") corner = 0;
      continue;
    }
    Vec3 v;
    if (!(fields >> v.x >> v.y >> v.z) || corner >= 3)
      throw Error(file + ":" + std::to_string(line_number) + ": bad vertex line");
    corners[corner++] = scale * v;
    if (corner == 3) builder.add(corners);
  }
  return builder.take();
}

}  // namespace

TriangleMesh read_stl(const std::filesystem::path& file, double scale) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open STL file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TriangleMesh mesh;
  if (looks_binary(bytes)) {
    mesh = read_binary(bytes, file.string(), scale);
  } else if (bytes.size() >= 84 && !is_text(bytes)) {
    throw Error(file.string() + ": binary STL of " + std::to_string(binary_triangle_count(bytes)) +
                " triangles should have " +
                std::to_string(84 + 50ull * binary_triangle_count(bytes)) + " bytes but has " +
                std::to_string(bytes.size()) + " (truncated, or not an STL file)");
  } else if (bytes.rfind("solid", 0) != 0) {
    throw Error(file.string() +
                ": neither binary STL (size does not match its triangle count) nor ASCII STL");
  } else {
    mesh = read_ascii(bytes, file.string(), scale);
  }
  require_usable(mesh, file.string());
  return mesh;
}

void write_stl_ascii(const std::filesystem::path& file, const TriangleMesh& mesh) {
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot write");
  const std::string name = mesh.name.empty() ? "spreadsim" : mesh.name;
  out.precision(9);
  out << "solid " << name << "\n";
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    const Vec3 n = mesh.normal(t);
    out << "  facet normal " << n.x << " " << n.y << " " << n.z << "\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = mesh.corner(t, k);
      out << "      vertex " << v.x << " " << v.y << " " << v.z << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  if (!out) throw Error(file.string() + ": write failed");
}

void write_stl_binary(const std::filesystem::path& file, const TriangleMesh& mesh) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw Error(file.string() + ": cannot write");
  char header[80] = {};
  std::snprintf(header, sizeof header, "spreadsim %s", mesh.name.c_str());
  out.write(header, 80);
  const auto count = static_cast<std::uint32_t>(mesh.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    float record[12];
    const Vec3 n = mesh.normal(t);
    record[0] = static_cast<float>(n.x), record[1] = static_cast<float>(n.y),
    record[2] = static_cast<float>(n.z);
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) record[3 + 3 * k + a] = static_cast<float>(mesh.corner(t, k)[a]);
    out.write(reinterpret_cast<const char*>(record), sizeof record);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  if (!out) throw Error(file.string() + ": write failed");
}

}  // namespace spreadsim::geometry
