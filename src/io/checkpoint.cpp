#include "io/checkpoint.hpp"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/binary_archive.hpp"
#include "core/error.hpp"

namespace spreadsim::io {
namespace {

constexpr char magic_v1[16] = "spreadsim-ckpt1";
constexpr char magic[16] = "spreadsim-ckpt2";
constexpr std::uint32_t format_version = 2;

struct Header {
  std::uint32_t version;
  std::uint32_t crc32;
  std::uint64_t state_key;
  std::uint64_t payload_bytes;
};

std::uint32_t crc32_of(const std::string& bytes) {
  return static_cast<std::uint32_t>(
      crc32_z(crc32_z(0, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

std::string payload_of(const dem::Simulation& simulation, const RunProgress& progress) {
  std::ostringstream out(std::ios::binary);
  BinaryWriter writer(out);
  simulation.save_state(writer);
  writer.array(progress.frame_times);
  writer.value(progress.wall_time_s);
  return std::move(out).str();
}

RunProgress restore_payload(std::istream& in, const std::string& source,
                            dem::Simulation& simulation) {
  BinaryReader reader(in, source);
  simulation.restore_state(reader);
  RunProgress progress;
  reader.array(progress.frame_times);
  reader.value(progress.wall_time_s);
  return progress;
}

std::string verified_payload(std::istream& in, const std::filesystem::path& file,
                             const StateKey& key) {
  Header header{};
  in.read(reinterpret_cast<char*>(&header), sizeof header);
  const std::string name = file.string();
  if (!in) throw Error(name + ": truncated checkpoint (its header is incomplete)");
  if (header.version != format_version)
    throw Error(name + ": checkpoint format " + std::to_string(header.version) +
                ", this spreadsim reads format " + std::to_string(format_version));
  if (header.state_key != key.value)
    throw Error(name + ": written for other values than those now in " + key.source +
                " (edited since the checkpoint was written?); put the file back as it was, or "
                "start the run again");
  std::string payload((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (payload.size() != header.payload_bytes)
    throw Error(name + ": truncated checkpoint (" + std::to_string(payload.size()) + " of " +
                std::to_string(header.payload_bytes) + " bytes)");
  if (crc32_of(payload) != header.crc32)
    throw Error(name + ": damaged checkpoint (its CRC-32 does not match)");
  return payload;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const dem::Simulation& simulation,
                      const RunProgress& progress, const StateKey& key) {
  const std::string payload = payload_of(simulation, progress);
  const Header header{format_version, crc32_of(payload), key.value, payload.size()};
  const std::filesystem::path temporary = file.string() + ".writing";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(temporary.string() + ": cannot write");
    out.write(magic, sizeof magic);
    out.write(reinterpret_cast<const char*>(&header), sizeof header);
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    out.flush();
    if (!out) throw Error(temporary.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) throw Error(file.string() + ": cannot move the checkpoint into place: " + ec.message());
}

RunProgress read_checkpoint(const std::filesystem::path& file, dem::Simulation& simulation,
                            const StateKey& key) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": no checkpoint to restart from");
  char header[sizeof magic] = {};
  in.read(header, sizeof header);
  if (std::memcmp(header, magic_v1, sizeof magic_v1) == 0) {
    RunProgress progress = restore_payload(in, file.string(), simulation);
    progress.verified = false;
    return progress;
  }
  if (std::memcmp(header, magic, sizeof magic) != 0)
    throw Error(file.string() + ": not a spreadsim checkpoint");
  std::istringstream payload(verified_payload(in, file, key), std::ios::binary);
  RunProgress progress = restore_payload(payload, file.string(), simulation);
  if (payload.peek() != std::char_traits<char>::eof())
    throw Error(file.string() + ": damaged checkpoint (bytes left after the state)");
  return progress;
}

}  // namespace spreadsim::io
