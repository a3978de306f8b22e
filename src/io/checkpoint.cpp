#include "io/checkpoint.hpp"

#include <cstring>
#include <fstream>

#include "core/binary_archive.hpp"
#include "core/error.hpp"

namespace spreadsim::io {
namespace {
constexpr char magic[16] = "spreadsim-ckpt1";
}

void write_checkpoint(const std::filesystem::path& file, const dem::Simulation& simulation, const RunProgress& progress) {
  const std::filesystem::path temporary = file.string() + ".writing";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(temporary.string() + ": cannot write");
    out.write(magic, sizeof magic);
    BinaryWriter writer(out);
    simulation.save_state(writer);
    writer.array(progress.frame_times);
    writer.value(progress.wall_time_s);
    out.flush();
    if (!out) throw Error(temporary.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) throw Error(file.string() + ": cannot move the checkpoint into place: " + ec.message());
}

RunProgress read_checkpoint(const std::filesystem::path& file, dem::Simulation& simulation) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": no checkpoint to restart from");
  char header[sizeof magic] = {};
  in.read(header, sizeof header);
  if (std::memcmp(header, magic, sizeof magic) != 0) throw Error(file.string() + ": not a spreadsim checkpoint");
  BinaryReader reader(in, file.string());
  simulation.restore_state(reader);
  RunProgress progress;
  reader.array(progress.frame_times);
  reader.value(progress.wall_time_s);
  return progress;
}

}  // namespace spreadsim::io
