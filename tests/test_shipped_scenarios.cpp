// Every scenario, study and spring-set file that ships under scenarios/ reads and resolves, as a
// user running it would first find out: `spreadsim run --check`, `spreadsim study --check`, and
// the actuator's reader.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "actuator/spring_sets.hpp"
#include "cli_fixture.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> shipped_toml_files() {
  std::vector<fs::path> files;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(build_info::source_dir) / "scenarios"))
    if (entry.is_regular_file() && entry.path().extension() == ".toml")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

bool is_study(const fs::path& file) {
  std::ifstream in(file);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return text.find("[[case]]") != std::string::npos || text.find("[[axis]]") != std::string::npos;
}

class ShippedScenarios : public CliTest {};

TEST_F(ShippedScenarios, EveryScenarioStudyAndSpringSetFileChecks) {
  const auto files = shipped_toml_files();
  // The demos, the paper's set-up with its 24 cases, its studies and the spring sets.
  ASSERT_GE(files.size(), 33u);
  int studies = 0, scenarios = 0;
  for (const auto& file : files) {
    if (file.filename() == "spring_sets.toml") {
      EXPECT_FALSE(actuator::read_actuator_design(file).sets.empty()) << file;
    } else if (is_study(file)) {
      ++studies;
      const fs::path out = dir_ / ("study_" + std::to_string(studies));
      EXPECT_EQ(run("study " + file.string() + " --check --out " + out.string()), 0)
          << file << "\n"
          << stderr_text();
      EXPECT_NE(stdout_text().find(", 0 would not"), std::string::npos) << file << stdout_text();
      EXPECT_FALSE(fs::exists(out)) << file << ": a check writes nothing";
    } else {
      ++scenarios;
      EXPECT_EQ(run("run --check " + file.string()), 0) << file << "\n" << stderr_text();
    }
  }
  EXPECT_GE(studies, 4);
  EXPECT_GE(scenarios, 28);
}

}  // namespace
}  // namespace spreadsim::test
