// Advisory locks on run folders and study cases: a second process working in the same place is
// refused, whoever it is, and the lock goes with its holder.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "core/error.hpp"
#include "io/folder_lock.hpp"
#include "io/run_folder.hpp"
#include "scratch_folder.hpp"
#include "study/case_store.hpp"

namespace spreadsim {
namespace {

namespace fs = std::filesystem;

class FolderLocks : public test::ScratchFolderTest {
 protected:
  // Another process (flock(1)) holding the lock of `path` for a few seconds.
  void hold_elsewhere(const fs::path& path) {
    const std::string command = "flock -n " + path.string() + " sleep 4 &";
    ASSERT_EQ(std::system(command.c_str()), 0);
    for (int i = 0; i < 200 && !io::lock_held(path); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(io::lock_held(path)) << "flock(1) did not take the lock";
  }
};

TEST_F(FolderLocks, ASecondTakeIsRefusedUntilTheFirstEndsAndTheLockFollowsARename) {
  fs::create_directories(dir_ / "run.partial");
  {
    std::optional<io::FolderLock> first = io::FolderLock::try_take(dir_ / "run.partial");
    ASSERT_TRUE(first);
    EXPECT_TRUE(io::lock_held(dir_ / "run.partial"));
    EXPECT_FALSE(io::FolderLock::try_take(dir_ / "run.partial"));
    fs::rename(dir_ / "run.partial", dir_ / "run");
    EXPECT_TRUE(io::lock_held(dir_ / "run"));
  }
  EXPECT_FALSE(io::lock_held(dir_ / "run"));
  EXPECT_TRUE(io::FolderLock::try_take(dir_ / "run"));
}

TEST_F(FolderLocks, ARestartOfAFolderInUseIsRefusedAndTheFolderKept) {
  fs::create_directories(dir_ / "run.partial");
  std::ofstream(dir_ / "run.partial" / "checkpoint.bin") << "state";
  hold_elsewhere(dir_ / "run.partial");
  for (const bool restart : {true, false}) {
    try {
      io::RunFolder::resumable(dir_ / "run", restart);
      FAIL() << "a folder in use was taken (restart " << restart << ")";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("in use by another spreadsim process"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(fs::exists(dir_ / "run.partial" / "checkpoint.bin"));
}

TEST_F(FolderLocks, ACaseLockedByAnotherProcessIsRunningAndCannotBeTaken) {
  const study::CaseStore store(dir_ / "study");
  study::StudyCase c;
  c.name = "case_0000";
  fs::create_directories(store.lock_file(c).parent_path());  // a study folder another runner made
  std::ofstream(store.lock_file(c))
      << 999999999 << "\n";  // names no live process: only the lock counts
  EXPECT_EQ(store.state(c), study::CaseState::pending);
  hold_elsewhere(store.lock_file(c));
  EXPECT_EQ(store.state(c), study::CaseState::running);
  EXPECT_FALSE(store.claim(c));
  EXPECT_TRUE(fs::exists(store.lock_file(c)));
}

}  // namespace
}  // namespace spreadsim
