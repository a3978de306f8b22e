#pragma once
// VTK XML PolyData files as ParaView and VTK's own readers expect them: binary arrays appended
// after the XML, each zlib-compressed in 32 KiB blocks, 64-bit headers (the layout of
// vtkXMLWriter with vtkZLibDataCompressor), and a reader for these and for ASCII arrays.
#include <cstdint>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include "core/vec3.hpp"

namespace spreadsim::io {

// One DataArray: its values' bytes (little-endian, as this machine's) and how VTK names the type.
struct VtkArray {
  std::string name;
  std::string type;  // Float32, Float64, Int32, Int64, UInt8, UInt16
  int components = 1;
  std::vector<std::uint8_t> bytes;
};

template <typename T>
const char* vtk_type_name() {
  if constexpr (std::is_same_v<T, float>)
    return "Float32";
  else if constexpr (std::is_same_v<T, double>)
    return "Float64";
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return "Int32";
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return "Int64";
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return "UInt8";
  else if constexpr (std::is_same_v<T, std::uint16_t>)
    return "UInt16";
  else
    static_assert(!sizeof(T), "no VTK type for this value type");
}

template <typename T>
VtkArray vtk_array(std::string name, const std::vector<T>& values, int components = 1) {
  VtkArray a{std::move(name), vtk_type_name<T>(), components, {}};
  const auto* first = reinterpret_cast<const std::uint8_t*>(values.data());
  a.bytes.assign(first, first + values.size() * sizeof(T));
  return a;
}

// Vectors as three Float32 or Float64 components.
template <typename Real>
VtkArray vtk_vectors(std::string name, const std::vector<Vec3>& values) {
  std::vector<Real> flat;
  flat.reserve(3 * values.size());
  for (const Vec3& v : values)
    for (const double c : {v.x, v.y, v.z}) flat.push_back(static_cast<Real>(c));
  return vtk_array(std::move(name), flat, 3);
}

// A PolyData piece: points, their data, and vertex or polygon cells (connectivity and offsets).
struct VtkPolyData {
  std::size_t points = 0;
  VtkArray position;
  std::vector<VtkArray> point_data;
  std::string active_scalars, active_vectors;  // ParaView's default colouring
  std::size_t verts = 0, polys = 0;
  std::vector<VtkArray> cells;  // connectivity then offsets, of the verts or the polys
};

// Written to `file` through a temporary beside it, so a reader never sees half a frame.
void write_vtk_polydata(const std::filesystem::path& file, const VtkPolyData& data);

// A VTK XML file read back: the values of its DataArrays, ASCII or appended raw binary
// (zlib-compressed or not, 32- or 64-bit headers), as doubles. Errors name the file and array.
struct VtkValues {
  std::vector<double> values;
  int components = 1;
};

class VtkXmlFile {
 public:
  explicit VtkXmlFile(const std::filesystem::path& file);
  bool has(const std::string& name) const;
  VtkValues array(const std::string& name) const;

 private:
  std::vector<double> decode_appended(const std::string& name, const std::string& type,
                                      std::size_t offset) const;
  std::string file_;
  std::string content_;
  std::size_t appended_ = std::string::npos;  // first byte after the '_' that opens the data
  bool header64_ = false, compressed_ = false;
};

}  // namespace spreadsim::io
