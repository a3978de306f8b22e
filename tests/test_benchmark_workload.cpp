// The static benchmark workloads' states: found in the shared folder, or a missing one named with
// where it goes and how to make it.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "process/benchmark_workload.hpp"
#include "scratch_folder.hpp"

namespace spreadsim::process {
namespace {

class BenchmarkWorkloadState : public test::ScratchFolderTest {};

std::string error_of(const std::filesystem::path& shared, const std::string& name) {
  try {
    (void)workload_particles_in(shared, name);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST_F(BenchmarkWorkloadState, MissingStateSaysWhereItGoesAndHowToMakeIt) {
  const std::string pack = error_of(dir_, "cohesive-pack");
  EXPECT_NE(pack.find((dir_ / "bench" / "cohesive-pack" / "particles.txt").string()),
            std::string::npos)
      << pack;
  EXPECT_NE(pack.find("bench/workloads/cohesive-pack/make_particles.py"), std::string::npos)
      << pack;
  EXPECT_NE(pack.find("--particles"), std::string::npos) << pack;
  const std::string pile = error_of(dir_, "cohesive-pile");
  EXPECT_NE(pile.find("settled state"), std::string::npos) << pile;
}

TEST_F(BenchmarkWorkloadState, PresentStateIsTheOneInTheSharedFolder) {
  const auto file = dir_ / "bench" / "cohesive-pile" / "particles.txt";
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << "# id x y z diameter vx vy vz\n";
  EXPECT_EQ(workload_particles_in(dir_, "cohesive-pile"), file);
}

}  // namespace
}  // namespace spreadsim::process
