// `spreadsim study` end to end: the same study run serially, with two workers and under mpirun
// with two and three ranks gives the same summary (timings aside), and `--status` reads it back.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "spreadsim/build_info.hpp"
#include "tiny_study.hpp"

namespace spreadsim::test {
namespace {

class StudyCli : public CliTest {
 protected:
  // Four cases of a two-particle fall, milliseconds each; duration and restitution vary, so the
  // cases' kinetic energies differ.
  std::filesystem::path write_study() const {
    write_tiny_base(dir_, "2e-4");
    return write("study.toml",
                 "base = \"tiny/base.toml\"\n"
                 "[[axis]]\nkey = \"simulation.duration_s\"\nvalues = [1e-4, 3e-4]\n"
                 "[[axis]]\nkey = \"material.restitution\"\nvalues = [0.5, 0.8]\n");
  }

  // summary.json without what differs between identical runs (wall time and rate).
  nlohmann::json summary_of(const std::string& out) const {
    auto summary = nlohmann::json::parse(std::ifstream(dir_ / out / "summary.json"));
    for (auto& row : summary["cases"]) {
      row.erase("wall_time_s");
      row.erase("particle_steps_per_s");
    }
    return summary;
  }

  int run_study(const std::string& launcher, const std::string& out,
                const std::string& options = "") const {
    const std::string command = launcher + " " + SPREADSIM_BINARY + " study " +
                                (dir_ / "study.toml").string() + " --out " + (dir_ / out).string() +
                                " " + options + " >" + (dir_ / (out + ".stdout")).string() + " 2>" +
                                (dir_ / (out + ".stderr")).string();
    return std::system(command.c_str());
  }
};

TEST_F(StudyCli, SerialAndWorkersGiveTheSameSummary) {
  write_study();
  ASSERT_EQ(run_study("", "serial", "--workers 1"), 0) << text_of(dir_ / "serial.stderr");
  ASSERT_EQ(run_study("", "workers", "--workers 2"), 0) << text_of(dir_ / "workers.stderr");
  const auto serial = summary_of("serial");
  ASSERT_EQ(serial["cases"].size(), 4u);
  for (const auto& row : serial["cases"]) EXPECT_EQ(row["state"], "done") << row.dump();
  // The cases differ: a longer fall ends with more kinetic energy.
  EXPECT_GT(serial["cases"][2]["kinetic_energy_j"].get<double>(),
            serial["cases"][0]["kinetic_energy_j"].get<double>());
  EXPECT_EQ(summary_of("workers"), serial);

  ASSERT_EQ(run("study " + (dir_ / "study.toml").string() + " --out " + (dir_ / "serial").string() +
                " --status"),
            0);
  EXPECT_NE(stdout_text().find("done: 4"), std::string::npos) << stdout_text();
  EXPECT_NE(stdout_text().find("pending: 0"), std::string::npos) << stdout_text();
}

// A preparation in which every particle leaves the domain (gravity a hundred million times the
// Earth's): it fails, not a silent success with nothing in it, and each case that shares it
// records its error in a .failed file although no case had made the study's folder yet.
TEST_F(StudyCli, AFailedSharedPreparationFailsItsCasesWithItsError) {
  const std::string mini = std::string(SPREADSIM_TEST_DATA_DIR) + "/spreading_mini.toml";
  write(
      "study.toml",
      "base = \"" + mini +
          "\"\n[set]\n\"powder.particles\" = 300\n\"geometry.reservoir_length_mm\" = 0.7\n"
          "\"geometry.bed_length_mm\" = 0.5\n\"analysis.window_start_mm\" = 0.1\n"
          "\"analysis.window_length_mm\" = 0.3\n\"simulation.gravity_m_s2\" = [0.0, 0.0, -1e9]\n"
          "[[axis]]\nkey = \"kinematics.type\"\nvalues = [\"none\", \"transverse_oscillation\"]\n");
  const int status = run_study("", "out");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << text_of(dir_ / "out.stderr");  // cases failed
  for (const char* name : {"case_0000.failed", "case_0001.failed"}) {
    const std::string failed = text_of(dir_ / "out" / "cases" / name);
    EXPECT_NE(failed.find("the shared preparation"), std::string::npos) << name << failed;
    EXPECT_NE(failed.find("every particle has left the bed and the reservoir"), std::string::npos)
        << name << failed;
  }
  EXPECT_NE(text_of(dir_ / "out.stdout").find("failed: 2"), std::string::npos)
      << text_of(dir_ / "out.stdout");
}

TEST_F(StudyCli, AFailedCaseFailsTheStudyAfterTheSummary) {
  write_tiny_base(dir_, "2e-4");
  // Two particles at one point: the case starts, and its state turns NaN at the first step.
  write("tiny/coincident.csv",
        "id,x,y,z,diameter\n1,0.5e-3,0.5e-3,0.1e-3,30e-6\n2,0.5e-3,0.5e-3,0.1e-3,30e-6\n");
  write("study.toml",
        "base = \"tiny/base.toml\"\n[[axis]]\nkey = \"particles.file\"\n"
        "values = [\"particles.csv\", \"coincident.csv\"]\n");
  EXPECT_EQ(WEXITSTATUS(run_study("", "out")), 3);  // a run failed
  EXPECT_NE(text_of(dir_ / "out.stderr").find("1 of 2 cases failed"), std::string::npos)
      << text_of(dir_ / "out.stderr");
  const auto summary = summary_of("out");
  EXPECT_EQ(summary["cases"][0]["state"], "done");
  EXPECT_EQ(summary["cases"][1]["state"], "failed");
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "cases" / "case_0001.failed"));
}

TEST_F(StudyCli, ACaseThatCannotStartStopsTheStudyBeforeAnyCaseRuns) {
  write_tiny_base(dir_, "2e-4");
  write("study.toml",
        "base = \"tiny/base.toml\"\n[[axis]]\nkey = \"material.restitution\"\nvalues = [0.5, 2.0]\n"
        "[[axis]]\nkey = \"simulation.duraton_s\"\nvalues = [1e-4]\n");  // misspelt
  ASSERT_EQ(WEXITSTATUS(run_study("", "checked", "--check")), 1);
  const std::string listed = text_of(dir_ / "checked.stderr");
  EXPECT_NE(listed.find("case_0000: "), std::string::npos) << listed;
  EXPECT_NE(listed.find("simulation.duraton_s"), std::string::npos) << listed;
  EXPECT_NE(listed.find("case_0001: "), std::string::npos) << listed;
  EXPECT_NE(text_of(dir_ / "checked.stdout")
                .find("checked 2 cases not done yet (of 2): 0 would start, 2 would not"),
            std::string::npos)
      << text_of(dir_ / "checked.stdout");
  // Without --check the same check runs first, and nothing runs.
  EXPECT_EQ(WEXITSTATUS(run_study("", "out")), 1);
  EXPECT_NE(text_of(dir_ / "out.stderr").find("2 of 2 cases would fail at their start"),
            std::string::npos)
      << text_of(dir_ / "out.stderr");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "cases" / "case_0000"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "summary.csv"));
}

TEST_F(StudyCli, TwoRunnersOnOneStudyRunEachCaseOnce) {
  write_tiny_base(dir_, "0.2");  // cases of about 0.3 s, so that the two runners overlap
  write("study.toml",
        "base = \"tiny/base.toml\"\n[[axis]]\nkey = \"material.restitution\"\n"
        "values = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8]\n");
  const std::string one = std::string(SPREADSIM_BINARY) + " study " +
                          (dir_ / "study.toml").string() + " --out " + (dir_ / "out").string() +
                          " --workers 1 --threads-per-case 1";
  const std::string both = "(" + one + " > " + (dir_ / "a.log").string() + " 2>&1; echo $? >> " +
                           (dir_ / "a.log").string() + ") & (" + one + " > " +
                           (dir_ / "b.log").string() + " 2>&1" + "; echo $? >> " +
                           (dir_ / "b.log").string() + ") & wait";
  ASSERT_EQ(std::system(both.c_str()), 0);
  const std::string logs = text_of(dir_ / "a.log") + text_of(dir_ / "b.log");
  std::size_t started = 0;
  for (auto at = logs.find(" started"); at != std::string::npos; at = logs.find(" started", at + 1))
    ++started;
  EXPECT_EQ(started, 6u) << logs;
  EXPECT_NE(logs.find("another runner has taken it"), std::string::npos)
      << "the runners did not overlap:\n"
      << logs;
  EXPECT_EQ(logs.find("FAILED"), std::string::npos) << logs;
  for (int i = 0; i < 6; ++i) {
    const auto name = "case_000" + std::to_string(i);
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "cases" / name / "metrics.json")) << name;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "cases" / (name + ".failed"))) << name;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "cases" / (name + ".running"))) << name;
  }
}

TEST_F(StudyCli, SharedPreparationGivesTheSummaryOfCasesPreparedAlone) {
  // Two kinematics of a 300-particle spread share one preparation.
  const std::string mini = std::string(SPREADSIM_TEST_DATA_DIR) + "/spreading_mini.toml";
  write(
      "study.toml",
      "base = \"" + mini +
          "\"\n"
          "[set]\n\"powder.particles\" = 300\n\"geometry.reservoir_length_mm\" = 0.7\n"
          "\"geometry.bed_length_mm\" = 0.5\n\"analysis.window_start_mm\" = 0.1\n"
          "\"analysis.window_length_mm\" = 0.3\n"
          "[[axis]]\nkey = \"kinematics.type\"\nvalues = [\"none\", \"transverse_oscillation\"]\n");
  ASSERT_EQ(run_study("", "shared"), 0) << text_of(dir_ / "shared.stderr");
  ASSERT_EQ(run_study("", "alone", "--no-shared-preparation"), 0) << text_of(dir_ / "alone.stderr");
  EXPECT_NE(text_of(dir_ / "shared.stdout").find("shared preparations: 1"), std::string::npos);
  EXPECT_NE(text_of(dir_ / "alone.stdout").find("shared preparations: 0"), std::string::npos);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_ / "shared" / "preparations"),
                          std::filesystem::directory_iterator{}),
            2);  // the preparation and its log
  const auto shared = summary_of("shared");
  for (const auto& row : shared["cases"]) EXPECT_EQ(row["state"], "done") << row.dump();
  EXPECT_NE(shared["cases"][0]["packing_fraction_mean"],
            shared["cases"][1]["packing_fraction_mean"]);
  EXPECT_EQ(summary_of("alone"), shared);
  // summary.csv says how each case's tool moved, and gives the transverse oscillation's layer
  // wavelength where xray fit-wavelength reads it.
  const auto summary = lines_of(dir_ / "shared" / "summary.csv");
  ASSERT_EQ(summary.size(), 3u);
  EXPECT_NE(
      summary[0].find(",kinematics_type,frequency_hz,amplitude_mm,amplitude_um,amplitude_deg,rpm,"
                      "traverse_velocity_mm_s,wavelength_mm,equivalent_rpm,"),
      std::string::npos)
      << summary[0];
  EXPECT_NE(summary[0].find(",effective_depth_mean_um,psd_peak_wavelength_mm_total,"),
            std::string::npos)
      << summary[0];
  EXPECT_NE(summary[1].find(",none,,,,,,100.0,,0.0,"), std::string::npos) << summary[1];
  EXPECT_NE(summary[2].find(",transverse_oscillation,477.0,0.087,87.0,,,100.0,"), std::string::npos)
      << summary[2];
  EXPECT_EQ(shared["cases"][1]["wavelength_mm"],
            shared["cases"][1]["psd_peak_wavelength_mm_total"]);

  // tools/validation_report.py tabulates and draws the finished cases.
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-matplotlib is not installed";
  const std::string report = std::string("/usr/bin/python3 ") + build_info::source_dir +
                             "/tools/validation_report.py " + (dir_ / "shared").string() + " " +
                             (dir_ / "report").string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(report.c_str()), 0);
  const auto results = lines_of(dir_ / "report" / "results.csv");
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].rfind("case,kinematics_type,frequency_hz,amplitude_mm,", 0), 0u)
      << results[0];
  EXPECT_EQ(results[1].rfind("case_0000,none,", 0), 0u) << results[1];
  EXPECT_EQ(results[2].rfind("case_0001,transverse_oscillation,477.0,0.087,", 0), 0u) << results[2];
  EXPECT_TRUE(std::filesystem::exists(dir_ / "report" / "packing_vs_frequency.png"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "report" / "top_views_477hz.png"));
  // The figure drawn again from results.csv alone, when the study folder is gone.
  std::filesystem::create_directories(dir_ / "redrawn");
  const std::string redraw = std::string("/usr/bin/python3 ") + build_info::source_dir +
                             "/tools/validation_report.py --from-results " +
                             (dir_ / "report" / "results.csv").string() + " " +
                             (dir_ / "redrawn").string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(redraw.c_str()), 0);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "redrawn" / "packing_vs_frequency.png"));
}

TEST_F(StudyCli, MpiRunsWithTwoAndThreeRanksGiveTheSerialSummary) {
#ifndef SPREADSIM_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  write_study();
  ASSERT_EQ(run_study("", "serial", "--workers 1"), 0) << text_of(dir_ / "serial.stderr");
  // Root is allowed (containers); more ranks than cores is fine for cases this small. Under
  // AddressSanitizer, leak checks stay with the serial runs: Open MPI's own start-up allocations
  // are never freed, in dlopen'ed modules no suppression can name.
  const std::string mpirun = std::string(
                                 "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                                 "ASAN_OPTIONS=detect_leaks=0 ") +
                             SPREADSIM_MPIEXEC + " --oversubscribe -n ";
  for (const char* ranks : {"2", "3"}) {
    const std::string out = std::string("mpi") + ranks;
    ASSERT_EQ(run_study(mpirun + ranks, out), 0) << text_of(dir_ / (out + ".stderr"));
    EXPECT_EQ(summary_of(out), summary_of("serial")) << ranks << " ranks";
    const std::string log = text_of(dir_ / (out + ".stderr"));
    EXPECT_NE(log.find("on rank 1"), std::string::npos)
        << log;  // cases went out to the other ranks
    EXPECT_NE(log.find(std::string("MPI ranks")), std::string::npos) << log;
  }
#endif
}

}  // namespace
}  // namespace spreadsim::test
