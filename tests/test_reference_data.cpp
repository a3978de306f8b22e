// data/reference holds copies of the shared reference tables; they must not drift apart.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "spreadsim/build_info.hpp"

namespace spreadsim {
namespace {

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ReferenceData, CopiesMatchTheSharedTables) {
  const std::filesystem::path copies(build_info::reference_dir);
  const std::filesystem::path shared = std::filesystem::path(build_info::shared_dir) / "reference";
  if (!std::filesystem::exists(shared)) GTEST_SKIP() << shared << " is absent";
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(shared)) {
    if (entry.path().extension() != ".csv") continue;
    const auto copy = copies / entry.path().filename();
    ASSERT_TRUE(std::filesystem::exists(copy)) << copy << " is missing";
    EXPECT_EQ(contents(copy), contents(entry.path())) << copy << " differs from " << entry.path();
    ++compared;
  }
  EXPECT_GE(compared, 8);
}

}  // namespace
}  // namespace spreadsim
