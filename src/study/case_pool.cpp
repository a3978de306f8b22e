#include "study/case_pool.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <string>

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

std::string describe(int status) {
  return WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                             : "exit status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

CasePool::CasePool(const StudyPlan& plan, const std::vector<StudyCase>& cases, const CaseStore& store,
                   const RunnerSettings& settings)
    : plan_(plan), cases_(cases), store_(store), settings_(settings) {}

CasePool::~CasePool() {
  for (const auto& [pid, position] : running_) ::kill(pid, SIGTERM);
  for (const auto& [pid, position] : running_) ::waitpid(pid, nullptr, 0);
}

void CasePool::start(std::size_t position, bool resume) {
  const StudyCase& c = cases_.at(position);
  fs::remove(store_.failure_file(c));
  running_[spawn(case_command(plan_, c, store_, settings_, resume), store_.log_file(c))] = position;
}

std::optional<FinishedCase> CasePool::reap(bool wait) {
  while (!running_.empty()) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, wait ? 0 : WNOHANG);
    if (pid == 0) return std::nullopt;
    if (pid < 0) throw Error("waiting for the study's cases failed");
    const auto it = running_.find(pid);
    if (it == running_.end()) continue;  // not one of ours
    const FinishedCase finished{it->second, WIFEXITED(status) && WEXITSTATUS(status) == 0};
    running_.erase(it);
    if (!finished.ok) {
      const StudyCase& c = cases_[finished.position];
      std::ofstream(store_.failure_file(c)) << describe(status) << "\n" << tail_of(store_.log_file(c));
    }
    return finished;
  }
  return std::nullopt;
}

}  // namespace spreadsim::study
