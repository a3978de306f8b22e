#include "io/vtk_xml.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.hpp"

namespace spreadsim::io {
namespace {

constexpr std::size_t kBlockBytes = 32768;  // vtkXMLWriter's default block size

void append_uint64(std::vector<std::uint8_t>& out, std::uint64_t value) {
  for (int b = 0; b < 8; ++b) out.push_back(static_cast<std::uint8_t>(value >> (8 * b)));
}

// The array as it sits in the appended data: the block header (block count, block size, size of
// a partial last block or 0, each block's compressed size), then the blocks.
std::vector<std::uint8_t> encoded(const VtkArray& a) {
  const std::size_t blocks = (a.bytes.size() + kBlockBytes - 1) / kBlockBytes;
  std::vector<std::uint8_t> body;
  std::vector<std::uint64_t> sizes;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t begin = b * kBlockBytes,
                      length = std::min(kBlockBytes, a.bytes.size() - begin);
    uLongf packed = compressBound(static_cast<uLong>(length));
    std::vector<std::uint8_t> block(packed);
    if (compress2(block.data(), &packed, a.bytes.data() + begin, static_cast<uLong>(length),
                  Z_DEFAULT_COMPRESSION) != Z_OK)
      throw Error("VTK array '" + a.name + "': compression failed");
    body.insert(body.end(), block.begin(), block.begin() + static_cast<std::ptrdiff_t>(packed));
    sizes.push_back(packed);
  }
  std::vector<std::uint8_t> out;
  append_uint64(out, blocks);
  append_uint64(out, kBlockBytes);
  append_uint64(out, a.bytes.size() % kBlockBytes);
  for (const std::uint64_t size : sizes) append_uint64(out, size);
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

class AppendedArrays {
 public:
  void tag(std::ostream& xml, const VtkArray& a, const char* indent) {
    xml << indent << "<DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\"";
    if (a.components != 1) xml << " NumberOfComponents=\"" << a.components << "\"";
    xml << " format=\"appended\" offset=\"" << data_.size() << "\"/>\n";
    const auto bytes = encoded(a);
    data_.insert(data_.end(), bytes.begin(), bytes.end());
  }
  const std::vector<std::uint8_t>& data() const { return data_; }

 private:
  std::vector<std::uint8_t> data_;
};

}  // namespace

void write_vtk_polydata(const std::filesystem::path& file, const VtkPolyData& d) {
  std::ostringstream xml;
  AppendedArrays appended;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\""
      << " compressor=\"vtkZLibDataCompressor\">\n  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << d.points << "\" NumberOfVerts=\"" << d.verts
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << d.polys << "\">\n";
  xml << "      <PointData";
  if (!d.active_scalars.empty()) xml << " Scalars=\"" << d.active_scalars << "\"";
  if (!d.active_vectors.empty()) xml << " Vectors=\"" << d.active_vectors << "\"";
  xml << ">\n";
  for (const VtkArray& a : d.point_data) appended.tag(xml, a, "        ");
  xml << "      </PointData>\n      <Points>\n";
  appended.tag(xml, d.position, "        ");
  xml << "      </Points>\n";
  if (!d.cells.empty()) {
    const char* kind = d.polys > 0 ? "Polys" : "Verts";
    xml << "      <" << kind << ">\n";
    for (const VtkArray& a : d.cells) appended.tag(xml, a, "        ");
    xml << "      </" << kind << ">\n";
  }
  xml << "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";

  std::filesystem::path partial = file;
  partial += ".part";
  {
    std::ofstream out(partial, std::ios::binary);
    if (!out) throw Error(file.string() + ": cannot write");
    const std::string head = xml.str();
    out.write(head.data(), static_cast<std::streamsize>(head.size()));
    out.write(reinterpret_cast<const char*>(appended.data().data()),
              static_cast<std::streamsize>(appended.data().size()));
    out << "\n  </AppendedData>\n</VTKFile>\n";
    if (!out) throw Error(file.string() + ": write failed");
  }
  std::filesystem::rename(partial, file);
}

namespace {

// The value of attribute `name` in the tag text, if present.
std::optional<std::string> attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t begin = at + key.size(), end = tag.find('"', begin);
  if (end == std::string::npos) return std::nullopt;
  return tag.substr(begin, end - begin);
}

std::size_t type_size(const std::string& type) {
  for (const auto& [name, size] :
       std::initializer_list<std::pair<const char*, std::size_t>>{{"Float32", 4},
                                                                  {"Float64", 8},
                                                                  {"Int8", 1},
                                                                  {"UInt8", 1},
                                                                  {"Int16", 2},
                                                                  {"UInt16", 2},
                                                                  {"Int32", 4},
                                                                  {"UInt32", 4},
                                                                  {"Int64", 8},
                                                                  {"UInt64", 8}})
    if (type == name) return size;
  return 0;
}

template <typename T>
T load(const std::uint8_t* p) {
  T value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

double value_at(const std::string& type, const std::uint8_t* p) {
  if (type == "Float32") return load<float>(p);
  if (type == "Float64") return load<double>(p);
  if (type == "Int8") return load<std::int8_t>(p);
  if (type == "UInt8") return load<std::uint8_t>(p);
  if (type == "Int16") return load<std::int16_t>(p);
  if (type == "UInt16") return load<std::uint16_t>(p);
  if (type == "Int32") return load<std::int32_t>(p);
  if (type == "UInt32") return load<std::uint32_t>(p);
  if (type == "Int64") return static_cast<double>(load<std::int64_t>(p));
  return static_cast<double>(load<std::uint64_t>(p));
}

}  // namespace

VtkXmlFile::VtkXmlFile(const std::filesystem::path& file) : file_(file.string()) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file_ + ": cannot open");
  content_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const std::size_t head = content_.find("<VTKFile");
  if (head == std::string::npos) throw Error(file_ + ": not a VTK XML file (no <VTKFile> element)");
  const std::string tag = content_.substr(head, content_.find('>', head) - head);
  if (attribute(tag, "byte_order").value_or("LittleEndian") != "LittleEndian")
    throw Error(file_ + ": big-endian VTK files are not read");
  header64_ = attribute(tag, "header_type").value_or("UInt32") == "UInt64";
  if (const auto compressor = attribute(tag, "compressor")) {
    if (*compressor != "vtkZLibDataCompressor")
      throw Error(file_ + ": compressor " + *compressor + " is not read (only zlib)");
    compressed_ = true;
  }
  const std::size_t data = content_.find("<AppendedData");
  if (data != std::string::npos) {
    const std::size_t underscore = content_.find('_', content_.find('>', data));
    if (underscore == std::string::npos)
      throw Error(file_ + ": appended data without its '_' marker");
    if (attribute(content_.substr(data, content_.find('>', data) - data), "encoding")
            .value_or("") != "raw")
      throw Error(file_ + ": only raw appended data is read (not base64)");
    appended_ = underscore + 1;
  }
}

bool VtkXmlFile::has(const std::string& name) const {
  const std::size_t at = content_.find("Name=\"" + name + "\"");
  return at != std::string::npos && at < std::min(appended_, content_.size());
}

VtkValues VtkXmlFile::array(const std::string& name) const {
  if (!has(name)) throw Error(file_ + ": no DataArray named '" + name + "'");
  const std::size_t at = content_.find("Name=\"" + name + "\"");
  const std::size_t start = content_.rfind("<DataArray", at), end = content_.find('>', at);
  if (start == std::string::npos || end == std::string::npos)
    throw Error(file_ + ": DataArray '" + name + "' is not closed");
  const std::string tag = content_.substr(start, end - start);
  const std::string type = attribute(tag, "type").value_or("");
  if (type_size(type) == 0)
    throw Error(file_ + ": DataArray '" + name + "' has type '" + type + "', which is not read");
  VtkValues out;
  const std::string components = attribute(tag, "NumberOfComponents").value_or("1");
  out.components = components == "1" ? 1 : components == "3" ? 3 : 0;
  if (out.components == 0)
    throw Error(file_ + ": DataArray '" + name + "' has " + components +
                " components (1 or 3 are read)");
  const std::string format = attribute(tag, "format").value_or("");
  if (format == "ascii") {
    const std::size_t close = content_.find("</DataArray>", end);
    if (close == std::string::npos) throw Error(file_ + ": DataArray '" + name + "' is not closed");
    std::istringstream text(content_.substr(end + 1, close - end - 1));
    for (double v; text >> v;) out.values.push_back(v);
    if (!text.eof())
      throw Error(file_ + ": DataArray '" + name + "' holds something that is not a number");
  } else if (format == "appended") {
    const std::string offset = attribute(tag, "offset").value_or("");
    std::size_t parsed = 0;
    unsigned long long value = 0;
    try {
      value = std::stoull(offset, &parsed);
    } catch (const std::exception&) {
      parsed = 0;
    }
    if (parsed == 0 || parsed != offset.size())
      throw Error(file_ + ": DataArray '" + name + "' has no valid offset");
    out.values = decode_appended(name, type, static_cast<std::size_t>(value));
  } else {
    throw Error(file_ + ": DataArray '" + name + "' has format '" + format +
                "' (ascii or appended are read)");
  }
  if (out.values.size() % static_cast<std::size_t>(out.components) != 0)
    throw Error(file_ + ": DataArray '" + name + "' holds " + std::to_string(out.values.size()) +
                " values, not a whole number of " + components + "-component tuples");
  return out;
}

std::vector<double> VtkXmlFile::decode_appended(const std::string& name, const std::string& type,
                                                std::size_t offset) const {
  const std::string where = file_ + ": DataArray '" + name + "'";
  if (appended_ == std::string::npos)
    throw Error(where + " is appended but the file has no appended data");
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(content_.data());
  const std::size_t size = content_.size(), word = header64_ ? 8 : 4;
  std::size_t at = appended_;
  if (offset > size - at) throw Error(where + ": offset beyond the end of the file");
  at += offset;
  const auto next_word = [&]() -> std::uint64_t {
    if (size - at < word) throw Error(where + ": truncated header");
    const std::uint64_t value =
        header64_ ? load<std::uint64_t>(bytes + at) : load<std::uint32_t>(bytes + at);
    at += word;
    return value;
  };
  std::vector<std::uint8_t> raw;
  if (!compressed_) {
    const std::uint64_t length = next_word();
    if (length > size - at)
      throw Error(where + ": " + std::to_string(length) + " bytes announced, fewer in the file");
    raw.assign(bytes + at, bytes + at + length);
  } else {
    const std::uint64_t blocks = next_word(), block_size = next_word(), last_size = next_word();
    if (blocks > (size - at) / word)
      throw Error(where + ": more blocks announced than the file holds");
    if (last_size > block_size) throw Error(where + ": last block larger than a block");
    std::vector<std::uint64_t> packed(blocks);
    for (auto& p : packed) p = next_word();
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::uint64_t expected = (b + 1 == blocks && last_size != 0) ? last_size : block_size;
      // Deflate expands at most about 1032-fold: a larger claim is a corrupt header.
      if (packed[b] > size - at || expected > 1032 * packed[b] + 64)
        throw Error(where + ": block " + std::to_string(b) + " is corrupt");
      const std::size_t before = raw.size();
      raw.resize(before + expected);
      uLongf produced = static_cast<uLongf>(expected);
      if (uncompress(raw.data() + before, &produced, bytes + at, static_cast<uLong>(packed[b])) !=
              Z_OK ||
          produced != expected)
        throw Error(where + ": block " + std::to_string(b) + " does not decompress");
      at += packed[b];
    }
  }
  const std::size_t value_size = type_size(type);
  if (raw.size() % value_size != 0)
    throw Error(where + ": its bytes are not a whole number of " + type + " values");
  std::vector<double> values(raw.size() / value_size);
  for (std::size_t k = 0; k < values.size(); ++k)
    values[k] = value_at(type, raw.data() + k * value_size);
  return values;
}

}  // namespace spreadsim::io
