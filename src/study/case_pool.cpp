#include "study/case_pool.hpp"

#include <sys/wait.h>

#include <csignal>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "study/child_process.hpp"

namespace spreadsim::study {
namespace {
namespace fs = std::filesystem;

// The command line of one case: the base scenario with the case's overrides (from its shared
// preparation, if it has one), or the restart of its checkpoint.
std::vector<std::string> case_command(const StudyPlan& plan, const StudyCase& c,
                                      const CaseStore& store, const RunnerSettings& settings,
                                      bool resume) {
  std::vector<std::string> args{settings.program.string(), "run", "--quiet", "--threads",
                                std::to_string(settings.threads_per_case)};
  if (resume) {
    args.insert(args.end(), {"--restart", store.partial_folder(c).string()});
    return args;
  }
  args.insert(args.end(), {plan.base_scenario.string(), "--out", store.run_folder(c).string()});
  for (const auto& assignment : c.assignments()) args.insert(args.end(), {"--set", assignment});
  if (const auto shared = settings.preparation_of.find(c.index);
      shared != settings.preparation_of.end())
    args.insert(args.end(), {"--from-preparation", shared->second.string()});
  return args;
}

}  // namespace

CasePool::CasePool(const StudyPlan& plan, const std::vector<StudyCase>& cases,
                   const CaseStore& store, const RunnerSettings& settings)
    : plan_(plan), cases_(cases), store_(store), settings_(settings) {}

CasePool::~CasePool() {
  for (const auto& [pid, position] : running_) ::kill(pid, SIGTERM);
  for (const auto& [pid, position] : running_) ::waitpid(pid, nullptr, 0);
}

void CasePool::start(std::size_t position, bool resume) {
  const StudyCase& c = cases_.at(position);
  fs::remove(store_.failure_file(c));
  running_[spawn_child(case_command(plan_, c, store_, settings_, resume), store_.log_file(c))] =
      position;
}

std::optional<FinishedCase> CasePool::reap(bool wait) {
  while (!running_.empty()) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, wait ? 0 : WNOHANG);
    if (pid == 0) return std::nullopt;
    if (pid < 0) throw Error("waiting for the study's cases failed");
    const auto it = running_.find(pid);
    if (it == running_.end()) continue;  // not one of ours
    const bool exited = WIFEXITED(status);
    const int code = exited ? WEXITSTATUS(status) : 0;
    const FinishedCase finished{it->second, exited && code == 0,
                                exited && (code == 128 + SIGINT || code == 128 + SIGTERM)};
    running_.erase(it);
    if (!finished.ok && !finished.stopped) {
      const StudyCase& c = cases_[finished.position];
      store_.record_failure(c, describe_exit(status) + "\n" + tail_of(store_.log_file(c)));
    }
    return finished;
  }
  return std::nullopt;
}

}  // namespace spreadsim::study
