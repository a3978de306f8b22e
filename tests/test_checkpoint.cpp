// Checkpoints refuse to continue a run that is not the one they were written by: a damaged or
// truncated file, or a scenario edited since, is an error naming the file, and nothing of the
// work folder is lost by the refusal.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/binary_archive.hpp"
#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "process/preparation.hpp"
#include "process/run_spreading.hpp"
#include "scratch_folder.hpp"
#include "small_spread.hpp"

namespace spreadsim::process {
namespace {

namespace fs = std::filesystem;
using test::small_spread;
using test::text_of;

constexpr std::size_t state_key_offset = 16 + 8;  // after the magic, the version and the CRC

SpreadingRunOptions options_for(const fs::path& out) {
  SpreadingRunOptions options;
  options.out_dir = out;
  return options;
}

void write_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// Gives the first key of that name in a TOML file another value.
void set_first(const fs::path& file, const std::string& key, const std::string& value) {
  std::string text = text_of(file);
  const auto at = text.find("\n" + key + " = ");
  ASSERT_NE(at, std::string::npos) << key << " is not in " << file;
  const auto from = at + key.size() + 4;
  write_bytes(file, text.replace(from, text.find('\n', from) - from, value));
}

// The message of the error a restart of `folder` throws, or "" when it restarts.
std::string restart_error(const fs::path& folder) {
  SpreadingRunOptions restart = options_for(folder.parent_path() / folder.stem());
  restart.restart = true;
  restart.pause_at_s = 1.5e-3;  // a moment after the checkpoint: enough to have restored it
  try {
    run_spreading(scenario_of_work_folder(folder), restart);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

class Checkpoint : public test::ScratchFolderTest {};

TEST_F(Checkpoint, ARestartRefusesADamagedFileOrAnEditedScenarioAndKeepsBoth) {
  SpreadingRunOptions first = options_for(dir_ / "run");
  first.pause_at_s = 1e-3;
  ASSERT_FALSE(run_spreading(small_spread(), first).finished);
  const fs::path partial = dir_ / "run.partial";
  const fs::path checkpoint = io::checkpoint_in(partial);
  const std::string good = text_of(checkpoint);
  const std::string scenario = text_of(partial / "scenario.toml");
  ASSERT_GT(good.size(), 10'000u);

  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  write_bytes(checkpoint, flipped);
  EXPECT_NE(restart_error(partial).find("damaged checkpoint"), std::string::npos)
      << restart_error(partial);
  EXPECT_EQ(text_of(checkpoint), flipped) << "the refusal changed the file";

  write_bytes(checkpoint, good.substr(0, good.size() - 100));
  EXPECT_NE(restart_error(partial).find("truncated checkpoint"), std::string::npos)
      << restart_error(partial);

  std::string other_key = good;
  other_key[state_key_offset] ^= 0x01;
  write_bytes(checkpoint, other_key);
  EXPECT_NE(restart_error(partial).find("edited since the checkpoint"), std::string::npos);

  write_bytes(checkpoint, good);
  set_first(partial / "scenario.toml", "friction", "0.5");
  const std::string edited = restart_error(partial);
  EXPECT_NE(edited.find("edited since the checkpoint"), std::string::npos) << edited;
  EXPECT_NE(edited.find((partial / "scenario.toml").string()), std::string::npos) << edited;
  EXPECT_EQ(text_of(checkpoint), good);

  write_bytes(partial / "scenario.toml", scenario);
  EXPECT_EQ(restart_error(partial), "");
  EXPECT_NE(text_of(partial / "log.txt").find("restart from the checkpoint"), std::string::npos);
}

TEST_F(Checkpoint, ARunFromAPreparationRefusesOneWhoseKeysWereEditedToFit) {
  SpreadingRunOptions prepare = options_for(dir_ / "prepared");
  prepare.preparation_only = true;
  ASSERT_TRUE(run_spreading(small_spread(), prepare).finished);
  // Edited so that the keys claim another settle time: the state was not prepared with it.
  set_first(dir_ / "prepared" / preparation_file, "settle_s", "0.02");
  SpreadingRunOptions from = options_for(dir_ / "spread");
  from.from_preparation = dir_ / "prepared";
  try {
    run_spreading(small_spread({"spreading.settle_s=0.02"}), from);
    FAIL() << "a state prepared with another settle time was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("edited since the checkpoint"), std::string::npos)
        << e.what();
  }
}

// A first-format file has no CRC: a damaged array length must be an error, not an allocation of
// what the length claims (the checkpoint fuzz target's first finding: 36 GB for a 1 kB file).
TEST(BinaryArchive, AnArrayLongerThanWhatIsLeftIsRefusedBeforeItIsAllocated) {
  std::ostringstream bytes(std::ios::binary);
  BinaryWriter writer(bytes);
  writer.value(std::uint64_t{4'500'000'000});  // the length of an array of doubles
  writer.value(1.0);
  std::istringstream in(bytes.str(), std::ios::binary);
  BinaryReader reader(in, "damaged.bin");
  std::vector<double> values;
  try {
    reader.array(values);
    FAIL() << "an array of 4.5e9 values was read from 16 bytes";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "damaged.bin: corrupt checkpoint (an array of 4500000000 values, 8 bytes left)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(values.empty());
}

}  // namespace
}  // namespace spreadsim::process
