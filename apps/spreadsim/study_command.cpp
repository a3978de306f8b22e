#include <algorithm>
#include <iostream>
#include <map>
#include <optional>

#include "commands.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/idle_cores.hpp"
#include "study/case_check.hpp"
#include "study/mpi_session.hpp"
#include "study/shared_preparation.hpp"
#include "study/summary.hpp"

namespace spreadsim::cli {
namespace {

struct StudyArguments {
  std::string study;
  std::string out;
  int workers = 0;  // 0: the idle cores over threads_per_case
  int threads_per_case = 1;
  bool status = false;
  bool retry_failed = false;
  bool quiet = false;
  bool no_shared_preparation = false;
  bool check = false;
};

void print_status(const std::vector<study::StudyCase>& cases, const study::CaseStore& store) {
  std::map<std::string, int> counts;
  for (const auto& c : cases) {
    const std::string state = to_string(store.state(c));
    ++counts[state];
    std::cout << c.name << " " << state;
    for (const auto& [key, value] : c.overrides) std::cout << " " << key << "=" << value;
    std::cout << "\n";
  }
  for (const char* state : {"done", "running", "partial", "failed", "pending"})
    std::cout << state << ": " << counts[state] << "\n";
}

// Every case not done yet must start: each problem is printed with its case, and any is an error
// (exit 1) before a single case runs.
void require_startable_cases(const study::StudyPlan& plan,
                             const std::vector<study::StudyCase>& cases,
                             const study::CaseStore& store, bool list_each) {
  std::vector<study::StudyCase> unfinished;
  for (const auto& c : cases)
    if (store.state(c) != study::CaseState::done) unfinished.push_back(c);
  const auto problems = study::check_cases(plan, unfinished);
  for (const auto& p : problems) std::cerr << p.case_name << ": " << p.error << "\n";
  if (list_each)
    std::cout << "checked " << unfinished.size() << " cases not done yet (of " << cases.size()
              << "): " << unfinished.size() - problems.size() << " would start, " << problems.size()
              << " would not\n";
  if (!problems.empty())
    throw Error(std::to_string(problems.size()) + " of " + std::to_string(unfinished.size()) +
                " cases would fail at their start (each above); nothing was run");
}

// Rank 0 of an MPI run (or the only process) dispatches and writes the summary; other ranks serve.
void run_cases_and_summarise(const StudyArguments& args, const study::StudyPlan& plan,
                             const std::vector<study::StudyCase>& cases,
                             const study::CaseStore& store, const study::RunnerSettings& settings,
                             const std::vector<study::SharedPreparation>& preparations,
                             const study::MpiSession* mpi) {
  if (mpi && mpi->rank() > 0) return mpi->serve(plan, cases, store, settings);
  require_startable_cases(plan, cases, store, false);
  const auto remote = mpi ? mpi->other_ranks() : nullptr;
  if (!args.quiet)
    std::cerr << "spreadsim study: " << args.study << " (" << cases.size() << " cases, "
              << args.workers << " workers x " << args.threads_per_case << " threads"
              << (mpi ? " on each of " + std::to_string(mpi->size()) + " MPI ranks" : "") << ") -> "
              << store.folder().string() << "\n";
  const std::size_t unprepared =
      study::make_shared_preparations(preparations, plan, cases, store, settings);
  auto report = study::run_cases(plan, cases, store, settings, remote.get());
  if (!settings.retry_failed) {  // else the runner took them up again, and they failed
    report.skipped -= unprepared;
    report.failed += unprepared;
  }
  study::write_summary(study::summarise(plan, cases, store), store);
  std::cout << "study folder: " << store.folder().string() << "\n"
            << "cases: " << cases.size() << ", ran: " << report.ran << ", failed: " << report.failed
            << ", skipped (done, running or failed before): " << report.skipped
            << (report.stopped ? ", stopped: " + std::to_string(report.stopped) : std::string())
            << "\n"
            << "shared preparations: " << preparations.size() << "\n"
            << "summary: " << (store.folder() / "summary.csv").string() << "\n"
            << "its page: spreadsim report " << store.folder().string() << "\n";
  if (report.stopped > 0 && report.failed == 0)
    throw RunFailed(std::to_string(report.stopped) +
                    " cases were stopped before their end; run the study again to continue them");
  if (report.failed > 0)
    throw RunFailed(std::to_string(report.failed) + " of " + std::to_string(cases.size()) +
                    " cases failed (their .failed files in " + (store.folder() / "cases").string() +
                    " hold each error; --retry-failed runs them again)");
}

// Cases at once: as many as the idle cores hold at threads_per_case each, unless given. More
// threads than cores make every case wait on the others at each step.
int workers_for(const StudyArguments& args) {
  const int cores = usable_cores();
  if (args.workers > 0) {
    if (args.workers * args.threads_per_case > cores && !args.quiet)
      std::cerr << "spreadsim study: warning: " << args.workers << " workers x "
                << args.threads_per_case << " threads exceed the " << cores
                << " cores; the cases will wait on each other\n";
    return args.workers;
  }
  return std::max(1, idle_cores() / args.threads_per_case);
}

void run_study(StudyArguments args) {
  ConfigDocument document = ConfigDocument::from_file(args.study);
  const study::StudyPlan plan = study::read_study(document);
  const auto cases = study::expand(plan);
  const study::CaseStore store(args.out.empty() ? "runs/" + plan.name : args.out);
  if (args.status) return print_status(cases, store);
  if (args.check) return require_startable_cases(plan, cases, store, true);
  args.workers = workers_for(args);
  study::RunnerSettings settings{std::filesystem::read_symlink("/proc/self/exe"),
                                 args.workers,
                                 args.threads_per_case,
                                 args.retry_failed,
                                 args.quiet ? nullptr : &std::cerr,
                                 {}};
  std::vector<study::SharedPreparation> preparations;
  if (!args.no_shared_preparation)
    preparations = study::plan_shared_preparations(plan, cases, store);
  for (const auto& p : preparations)
    for (const std::size_t index : p.cases) settings.preparation_of[index] = p.folder;
  std::optional<study::MpiSession> mpi;
  if (study::MpiSession::launched()) mpi.emplace();
  try {
    run_cases_and_summarise(args, plan, cases, store, settings, preparations,
                            mpi ? &*mpi : nullptr);
  } catch (const std::exception& e) {
    if (mpi) mpi->abort(e.what());
    throw;
  }
}

}  // namespace

void add_study_command(CLI::App& app) {
  auto args = std::make_shared<StudyArguments>();
  CLI::App* cmd = app.add_subcommand("study",
                                     "Run a parameter study: a base scenario swept over axes, "
                                     "resumable; under mpirun across the ranks");
  cmd->add_option("study", args->study, "Study TOML file")->required();
  cmd->add_option("--out", args->out, "Study folder (default: runs/<study name>)");
  cmd->add_option(
         "--workers", args->workers,
         "Cases run at once (on each MPI rank; default: the idle cores over --threads-per-case)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads-per-case", args->threads_per_case,
                  "OpenMP threads of each case (default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--status", args->status,
                "Print each case's state (done, running, partial, failed, pending) and stop");
  cmd->add_flag("--retry-failed", args->retry_failed, "Run failed cases again");
  cmd->add_flag("--check", args->check,
                "Read and resolve every case not done yet, print each problem and stop (a study "
                "always does this "
                "before its first case, and runs nothing when a case would fail)");
  cmd->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  cmd->add_flag("--no-shared-preparation", args->no_shared_preparation,
                "Prepare every spreading case's powder itself (default: cases that differ only in "
                "kinematics, "
                "traverse velocity, relax, analysis or output start from one shared preparation)");
  cmd->callback([args] { run_study(*args); });
}

}  // namespace spreadsim::cli
