// Parameter studies: axes and exclusions expand into cases, the case store reads each case's
// state from the folder, and a study run is resumable: done cases are never run again, a failing
// case is recorded and does not stop the others.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "scratch_folder.hpp"
#include "study/runner.hpp"
#include "study/summary.hpp"
#include "tiny_study.hpp"

namespace spreadsim::study {
namespace {

class Study : public test::ScratchFolderTest {
 protected:
  // A tiny explicit scenario (two particles, 200 steps) so that cases take milliseconds.
  std::filesystem::path tiny_base() const { return test::write_tiny_base(dir_, "2e-4"); }
  StudyPlan plan_of(const std::string& text) const {
    const auto file = write("study.toml", text);
    ConfigDocument document = ConfigDocument::from_file(file);
    return read_study(document);
  }
};

TEST_F(Study, AxesMultiplyInOrderAndExclusionsDropCases) {
  tiny_base();
  const StudyPlan plan = plan_of(
      "base = \"tiny/base.toml\"\n[set]\n\"material.friction\" = 0.5\n"
      "[[axis]]\nkey = \"kinematics.type\"\nvalues = [\"none\", \"transverse_oscillation\"]\n"
      "[[axis]]\nkey = \"kinematics.rpm\"\nrange = {start = 250.0, stop = 750.0, count = 3}\n"
      "[[exclude]]\n\"kinematics.type\" = \"none\"\n\"kinematics.rpm\" = 500.0\n");
  EXPECT_EQ(plan.name, "study");
  const auto cases = expand(plan);
  ASSERT_EQ(cases.size(), 5u);  // 2 x 3, one excluded
  EXPECT_EQ(cases[0].name, "case_0000");
  EXPECT_EQ(cases[1].name, "case_0002");  // case_0001 (none, 500 rpm) is excluded; names stay put
  const std::vector<std::string> first{"material.friction=0.5", "kinematics.type='none'",
                                       "kinematics.rpm=250.0"};
  EXPECT_EQ(cases[0].assignments(), first);
  EXPECT_EQ(cases[4].assignments()[1], "kinematics.type='transverse_oscillation'");
  EXPECT_EQ(cases[4].assignments()[2], "kinematics.rpm=750.0");
}

TEST_F(Study, ListedCasesEachMultiplyTheAxes) {
  tiny_base();
  const StudyPlan plan = plan_of(
      "base = \"tiny/base.toml\"\n[set]\n\"material.friction\" = 0.5\n"
      "[[case]]\n\"kinematics.type\" = \"none\"\n"
      "[[case]]\n\"kinematics.type\" = \"transverse_oscillation\"\n\"kinematics.amplitude_mm\" = "
      "0.02\n"
      "[[axis]]\nkey = \"material.restitution\"\nvalues = [0.4, 0.6]\n"
      "[[exclude]]\n\"kinematics.type\" = \"none\"\n\"material.restitution\" = 0.6\n");
  const auto cases = expand(plan);
  ASSERT_EQ(cases.size(), 3u);  // 2 listed x 2 values, one excluded
  const std::vector<std::string> first{"material.friction=0.5", "kinematics.type='none'",
                                       "material.restitution=0.4"};
  EXPECT_EQ(cases[0].assignments(), first);
  const std::vector<std::string> last{"material.friction=0.5", "kinematics.amplitude_mm=0.02",
                                      "kinematics.type='transverse_oscillation'",
                                      "material.restitution=0.6"};
  EXPECT_EQ(cases[2].assignments(), last);
  EXPECT_EQ(cases[2].name, "case_0003");
}

TEST_F(Study, SummaryCsvHasAColumnForEveryKeyAnyCaseSets) {
  const nlohmann::json summary{
      {"study", "s"},
      {"cases",
       {{{"case", "case_0000"},
         {"state", "pending"},
         {"parameters", {{"kinematics.type", "none"}}}},
        {{"case", "case_0001"},
         {"state", "pending"},
         {"parameters",
          {{"kinematics.amplitude_mm", "0.02"}, {"kinematics.type", "transverse_oscillation"}}}}}}};
  const CaseStore store(dir_ / "out");
  std::filesystem::create_directories(dir_ / "out");
  write_summary(summary, store);
  const auto csv = lines_of(dir_ / "out" / "summary.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].rfind("case,state,kinematics.amplitude_mm,kinematics.type,kinematics_type,", 0),
            0u)
      << csv[0];
  EXPECT_EQ(csv[1].rfind("case_0000,pending,,none,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("case_0001,pending,0.02,transverse_oscillation,", 0), 0u) << csv[2];
}

// An actuator-driven case adds its set and amplitudes as the last columns; a study without one
// has none of them.
TEST_F(Study, SummaryCsvHasTheActuatorsColumnsWhereACaseIsDriven) {
  nlohmann::json summary{
      {"study", "s"},
      {"cases",
       {{{"case", "case_0000"}, {"state", "done"}, {"parameters", nlohmann::json::object()}},
        {{"case", "case_0001"},
         {"state", "done"},
         {"parameters", nlohmann::json::object()},
         {"actuator_spring_set", "C"},
         {"actuator_target_amplitude_um", 50.0},
         {"actuator_free_amplitude_um", 49.18},
         {"actuator_amplitude_um", 49.2}}}}};
  const CaseStore store(dir_ / "out");
  std::filesystem::create_directories(dir_ / "out");
  write_summary(summary, store);
  auto csv = lines_of(dir_ / "out" / "summary.csv");
  ASSERT_EQ(csv.size(), 3u);
  const std::string columns =
      ",actuator_spring_set,actuator_target_amplitude_um,actuator_free_amplitude_um,"
      "actuator_amplitude_um";
  EXPECT_TRUE(csv[0].ends_with(columns)) << csv[0];
  EXPECT_TRUE(csv[1].ends_with(",,,,")) << csv[1];
  EXPECT_TRUE(csv[2].ends_with(",C,50.0,49.18,49.2")) << csv[2];
  summary["cases"].erase(1);
  write_summary(summary, store);
  csv = lines_of(dir_ / "out" / "summary.csv");
  EXPECT_EQ(csv[0].find("actuator"), std::string::npos) << csv[0];
}

TEST(StudySummary, OnlyAPlainTransverseOscillationGivesTheWavelengthFitAWavelength) {
  nlohmann::json metrics{
      {"psd_peak_wavelength_mm_total", 0.42},
      {"scenario",
       {{"kinematics",
         {{"type", "transverse_oscillation"}, {"frequency_hz", 250.0}, {"amplitude_mm", 0.03}}},
        {"spreading", {{"traverse_velocity_mm_s", 25.0}}}}}};
  const nlohmann::json plain = motion_columns(metrics);
  EXPECT_EQ(plain["wavelength_mm"], 0.42);
  EXPECT_EQ(plain["amplitude_um"], 30.0);
  metrics["scenario"]["kinematics"]["terms"] = nlohmann::json::array(
      {{{"type", "vertical_oscillation"}, {"amplitude_um", 5.0}, {"frequency_hz", 250.0}}});
  const nlohmann::json vibrated = motion_columns(metrics);
  EXPECT_FALSE(vibrated.contains("wavelength_mm")) << vibrated.dump();
  EXPECT_EQ(vibrated["frequency_hz"], 250.0);
}

TEST_F(Study, ErrorsNameTheKey) {
  tiny_base();
  const auto error_of = [&](const std::string& text) {
    try {
      plan_of(text);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("base = \"tiny/base.toml\"\n[[axis]]\nvalues = [1]\n").find("axis[0].key"),
            std::string::npos);
  EXPECT_NE(error_of("base = \"tiny/base.toml\"\n[[axis]]\nkey = \"a.b\"\n").find("values"),
            std::string::npos);
  EXPECT_NE(error_of("base = \"tiny/base.toml\"\n[[axis]]\nkey = \"a.b\"\nrange = {start = 1.0, "
                     "stop = 2.0, count = 1}\n")
                .find("axis[0].range.count"),
            std::string::npos);
  EXPECT_NE(error_of("base = \"nowhere.toml\"\n").find("base"), std::string::npos);
  EXPECT_NE(error_of("base = \"tiny/base.toml\"\nworkers = 3\n").find("workers"),
            std::string::npos);
  // A name is a folder name, not a path; the axes may not multiply into an unbounded study.
  EXPECT_NE(error_of("base = \"tiny/base.toml\"\nname = \"../elsewhere\"\n").find("name"),
            std::string::npos);
  std::string huge = "base = \"tiny/base.toml\"\n";
  for (int axis = 0; axis < 16; ++axis)
    huge += "[[axis]]\nkey = \"k.a" + std::to_string(axis) +
            "\"\nrange = {start = 0.0, stop = 1.0, count = 16}\n";
  EXPECT_NE(error_of(huge).find("more than 100000"), std::string::npos) << error_of(huge);
  // Two axes on one key would override each other; a misspelt exclusion would never match.
  EXPECT_NE(error_of("base = \"tiny/base.toml\"\n[[axis]]\nkey = \"a.b\"\nvalues = [1]\n"
                     "[[axis]]\nkey = \"a.b\"\nvalues = [2]\n")
                .find("axis[1].key"),
            std::string::npos);
  EXPECT_NE(
      error_of("base = \"tiny/base.toml\"\n[[axis]]\nkey = \"kinematics.rpm\"\nvalues = [1.0]\n"
               "[[exclude]]\n\"kinematics.rmp\" = 1.0\n")
          .find("kinematics.rmp"),
      std::string::npos);
}

TEST_F(Study, AnExclusionMatchesANumberHoweverItIsWritten) {
  tiny_base();
  const StudyPlan plan = plan_of(
      "base = \"tiny/base.toml\"\n[[axis]]\nkey = \"kinematics.rpm\"\nvalues = [250.0, 500.0]\n"
      "[[exclude]]\n\"kinematics.rpm\" = 500\n");
  const auto cases = expand(plan);
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].assignments()[0], "kinematics.rpm=250.0");
}

TEST_F(Study, CaseStoreReadsStatesFromTheFolder) {
  const CaseStore store(dir_ / "s");
  StudyCase c;
  c.name = "case_0000";
  EXPECT_EQ(store.state(c), CaseState::pending);
  std::filesystem::create_directories(store.partial_folder(c));
  std::ofstream(store.partial_folder(c) / "checkpoint.bin") << "x";
  EXPECT_EQ(store.state(c), CaseState::partial);
  std::ofstream(store.lock_file(c)) << ::getpid() << "\n";  // a live process works on it
  EXPECT_EQ(store.state(c), CaseState::running);
  std::ofstream(store.lock_file(c)) << 999999999 << "\n";  // a dead one: the lock is stale
  EXPECT_EQ(store.state(c), CaseState::partial);
  // A runner on another host (an MPI run sharing the folder) is judged by its heartbeat.
  std::ofstream(store.lock_file(c)) << 12 << " another-host.example\n";
  EXPECT_EQ(store.state(c), CaseState::running);
  std::filesystem::last_write_time(
      store.lock_file(c),
      std::filesystem::file_time_type::clock::now() - lock_expiry - std::chrono::seconds(1));
  EXPECT_EQ(store.state(c), CaseState::partial);
  store.refresh(c);
  EXPECT_EQ(store.state(c), CaseState::running);
  std::filesystem::remove(store.lock_file(c));
  EXPECT_EQ(store.state(c), CaseState::partial);
  {
    const std::optional<CaseClaim> claim = store.claim(c);  // this process, on this host
    ASSERT_TRUE(claim);
    EXPECT_EQ(store.state(c), CaseState::running);
    EXPECT_FALSE(store.claim(c)) << "one case was taken twice";
  }
  EXPECT_FALSE(std::filesystem::exists(store.lock_file(c)));
  EXPECT_EQ(store.state(c), CaseState::partial);
  std::ofstream(store.failure_file(c)) << "exit status 1\n";
  EXPECT_EQ(store.state(c), CaseState::failed);
  std::filesystem::create_directories(store.run_folder(c));
  std::ofstream(store.run_folder(c) / "metrics.json") << "{}";
  EXPECT_EQ(store.state(c), CaseState::done);
}

TEST_F(Study, ResumedStudyRunsOnlyWhatIsMissingAndRecordsFailures) {
  tiny_base();
  const StudyPlan plan = plan_of(
      "base = \"tiny/base.toml\"\n"
      "[[axis]]\nkey = \"material.restitution\"\nvalues = [0.2, 0.5, 1.5, 0.8]\n");
  const auto cases = expand(plan);
  const CaseStore store(dir_ / "out");
  const RunnerReport first =
      run_cases(plan, cases, store, {SPREADSIM_BINARY, 2, 1, false, nullptr, {}});
  EXPECT_EQ(first.ran, 3u);
  EXPECT_EQ(first.failed, 1u);  // restitution 1.5 is rejected by the scenario reader
  EXPECT_EQ(store.state(cases[2]), CaseState::failed);
  std::ifstream failure(store.failure_file(cases[2]));
  const std::string why((std::istreambuf_iterator<char>(failure)),
                        std::istreambuf_iterator<char>());
  EXPECT_NE(why.find("material.restitution"), std::string::npos) << why;

  // A crash took case 1 with it: its folder is gone. The rerun runs it alone.
  const auto stamp = std::filesystem::last_write_time(store.run_folder(cases[0]) / "metrics.json");
  std::filesystem::remove_all(store.run_folder(cases[1]));
  const RunnerReport second =
      run_cases(plan, cases, store, {SPREADSIM_BINARY, 2, 1, false, nullptr, {}});
  EXPECT_EQ(second.ran, 1u);
  EXPECT_EQ(second.skipped, 3u);
  EXPECT_EQ(std::filesystem::last_write_time(store.run_folder(cases[0]) / "metrics.json"), stamp);

  write_summary(summarise(plan, cases, store), store);
  const auto summary = nlohmann::json::parse(std::ifstream(dir_ / "out" / "summary.json"));
  ASSERT_EQ(summary["cases"].size(), 4u);
  EXPECT_EQ(summary["cases"][1]["state"], "done");
  EXPECT_EQ(summary["cases"][2]["state"], "failed");
  EXPECT_EQ(summary["cases"][3]["parameters"]["material.restitution"], "0.8");
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "summary.csv"));
}

TEST_F(Study, KilledRunnerResumesToCompletionWithoutRepeatingAFinishedCase) {
  // Cases of about 0.3 s each; the runner is killed with SIGKILL once some are done.
  test::write_tiny_base(dir_, "0.2", false);
  const auto study = write("study.toml",
                           "base = \"tiny/base.toml\"\n[[axis]]\nkey = \"material.friction\"\n"
                           "values = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]\n");
  const std::string out = (dir_ / "out").string();
  const std::string command =
      std::string(SPREADSIM_BINARY) + " study " + study.string() + " --quiet --out " + out;
  const pid_t runner = ::fork();
  ASSERT_GE(runner, 0);
  if (runner == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + command + " >/dev/null 2>&1").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ConfigDocument document = ConfigDocument::from_file(study);
  const auto cases = expand(read_study(document));
  const CaseStore store(dir_ / "out");
  const auto done = [&] {
    std::size_t n = 0;
    for (const auto& c : cases) n += store.state(c) == CaseState::done;
    return n;
  };
  for (int wait = 0; wait < 600 && done() < 2; ++wait) ::usleep(50'000);
  ::kill(runner, SIGKILL);
  ::waitpid(runner, nullptr, 0);
  // Its child goes with it (SIGTERM on the parent's death); wait until no case is running.
  const auto running = [&] {
    for (const auto& c : cases)
      if (store.state(c) == CaseState::running) return true;
    return false;
  };
  for (int wait = 0; wait < 200 && running(); ++wait) ::usleep(50'000);
  ASSERT_FALSE(running());
  const std::size_t finished = done();
  ASSERT_GE(finished, 2u);
  ASSERT_LT(finished, cases.size()) << "the study ended before it could be killed";
  std::vector<std::filesystem::file_time_type> stamps;
  for (const auto& c : cases)
    if (store.state(c) == CaseState::done)
      stamps.push_back(std::filesystem::last_write_time(store.run_folder(c) / "metrics.json"));

  EXPECT_EQ(std::system((command + " >/dev/null 2>&1").c_str()), 0);
  EXPECT_EQ(done(), cases.size());
  for (std::size_t k = 0; k < stamps.size(); ++k)
    EXPECT_EQ(std::filesystem::last_write_time(store.run_folder(cases[k]) / "metrics.json"),
              stamps[k])
        << cases[k].name;
}

}  // namespace
}  // namespace spreadsim::study
