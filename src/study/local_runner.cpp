#include "study/local_runner.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <map>

#include "core/error.hpp"

namespace spreadsim::study {
namespace {
namespace fs = std::filesystem;

// The command line of one case: the base scenario with the case's overrides, or the restart of
// its checkpoint.
std::vector<std::string> case_command(const StudyPlan& plan, const StudyCase& c, const CaseStore& store,
                                      const RunnerSettings& settings, bool resume) {
  std::vector<std::string> args{settings.program.string(), "run", "--quiet", "--threads",
                                std::to_string(settings.threads_per_case)};
  if (resume) {
    args.insert(args.end(), {"--restart", store.partial_folder(c).string()});
    return args;
  }
  args.insert(args.end(), {plan.base_scenario.string(), "--out", store.run_folder(c).string()});
  for (const auto& assignment : c.assignments()) args.insert(args.end(), {"--set", assignment});
  return args;
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw Error("cannot start a case: fork failed");
  if (pid > 0) return pid;
  // In the child: die with the runner, write to the case's log.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
  }
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  ::_exit(127);
}

std::string tail_of(const fs::path& file) {
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.size() > 2000 ? text.substr(text.size() - 2000) : text;
}

}  // namespace

RunnerReport run_cases(const StudyPlan& plan, const std::vector<StudyCase>& cases, const CaseStore& store,
                       const RunnerSettings& settings) {
  RunnerReport report;
  std::map<pid_t, const StudyCase*> running;
  const auto finish_one = [&] {
    int status = 0;
    const pid_t pid = ::wait(&status);
    if (pid <= 0) return;
    const StudyCase& c = *running.at(pid);
    running.erase(pid);
    fs::remove(store.lock_file(c));
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok) {
      ++report.ran;
    } else {
      ++report.failed;
      std::ofstream(store.failure_file(c)) << (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                                                   : "exit status " + std::to_string(WEXITSTATUS(status)))
                                           << "\n" << tail_of(store.log_file(c));
    }
    if (settings.progress)
      *settings.progress << "study " << plan.name << ": " << c.name << (ok ? " done" : " FAILED (see " + store.failure_file(c).string() + ")")
                         << "\n" << std::flush;
  };
  for (const StudyCase& c : cases) {
    const CaseState state = store.state(c);
    if (state == CaseState::done || state == CaseState::running || (state == CaseState::failed && !settings.retry_failed)) {
      ++report.skipped;
      continue;
    }
    while (static_cast<int>(running.size()) >= settings.workers) finish_one();
    fs::remove(store.failure_file(c));
    const pid_t pid = spawn(case_command(plan, c, store, settings, state == CaseState::partial), store.log_file(c));
    std::ofstream(store.lock_file(c)) << pid << "\n";
    running[pid] = &c;
    if (settings.progress)
      *settings.progress << "study " << plan.name << ": " << c.name << (state == CaseState::partial ? " resumed" : " started") << "\n"
                         << std::flush;
  }
  while (!running.empty()) finish_one();
  return report;
}

}  // namespace spreadsim::study
