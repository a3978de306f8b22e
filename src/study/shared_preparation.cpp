#include "study/shared_preparation.hpp"

#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <thread>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/checkpoint.hpp"
#include "io/folder_lock.hpp"
#include "process/preparation.hpp"
#include "study/child_process.hpp"

namespace spreadsim::study {
namespace {

namespace fs = std::filesystem;

// The case's preparation id, or nothing for a case that is no spreading run or cannot be read.
std::optional<std::string> preparation_id_of(const StudyPlan& plan, const StudyCase& c) {
  try {
    ConfigDocument document = case_document(plan, c);
    if (!process::is_spreading_scenario(document)) return std::nullopt;
    return process::preparation_id(process::read_spreading_scenario(document));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

const StudyCase& case_with_index(const std::vector<StudyCase>& cases, std::size_t index) {
  for (const StudyCase& c : cases)
    if (c.index == index) return c;
  throw Error("no case with index " + std::to_string(index));
}

bool waits_for_it(const SharedPreparation& p, const std::vector<StudyCase>& cases,
                  const CaseStore& store, bool retry_failed) {
  for (const std::size_t index : p.cases) {
    const CaseState state = store.state(case_with_index(cases, index));
    if (state == CaseState::pending || (state == CaseState::failed && retry_failed)) return true;
  }
  return false;
}

fs::path partial_of(const SharedPreparation& p) {
  return p.folder.string() + ".partial";
}

// `spreadsim prepare` with the first case's overrides, or the restart of an unfinished one.
std::vector<std::string> preparation_command(const SharedPreparation& p, const StudyPlan& plan,
                                             const std::vector<StudyCase>& cases,
                                             const RunnerSettings& settings) {
  const fs::path partial = partial_of(p);
  std::vector<std::string> args{settings.program.string(), "prepare", "--quiet", "--threads",
                                std::to_string(settings.threads_per_case)};
  if (io::has_checkpoint(partial)) {  // else it is made afresh, as a case is
    args.insert(args.end(), {"--restart", partial.string()});
    return args;
  }
  args.insert(args.end(), {plan.base_scenario.string(), "--out", p.folder.string()});
  for (const auto& assignment : case_with_index(cases, p.cases.front()).assignments())
    args.insert(args.end(), {"--set", assignment});
  return args;
}

fs::path log_of(const SharedPreparation& p) {
  return p.folder.string() + ".log";
}

// A preparation another runner is making (a second study on the same folder) is waited for.
void wait_while_another_makes(const SharedPreparation& p,
                              const std::function<void(const std::string&)>& say) {
  if (!io::lock_held(partial_of(p))) return;
  say("preparation " + p.id + " is being made by another runner; waiting for it");
  while (io::lock_held(partial_of(p))) std::this_thread::sleep_for(std::chrono::seconds(2));
}

std::size_t fail_cases_of(const SharedPreparation& p, int status,
                          const std::vector<StudyCase>& cases, const CaseStore& store,
                          bool retry_failed) {
  std::size_t failed = 0;
  for (const std::size_t index : p.cases) {
    const StudyCase& c = case_with_index(cases, index);
    const CaseState state = store.state(c);
    if (state != CaseState::pending && !(state == CaseState::failed && retry_failed)) continue;
    store.record_failure(c, "the shared preparation " + p.folder.string() + " failed (" +
                                describe_exit(status) + ")\n" + tail_of(log_of(p)));
    ++failed;
  }
  return failed;
}

}  // namespace

std::vector<SharedPreparation> plan_shared_preparations(const StudyPlan& plan,
                                                        const std::vector<StudyCase>& cases,
                                                        const CaseStore& store) {
  std::map<std::string, std::vector<std::size_t>> by_id;
  for (const StudyCase& c : cases)
    if (const auto id = preparation_id_of(plan, c)) by_id[*id].push_back(c.index);
  std::vector<SharedPreparation> shared;
  for (auto& [id, indices] : by_id)
    if (indices.size() >= 2)
      shared.push_back({id, store.folder() / "preparations" / id, std::move(indices)});
  return shared;
}

std::size_t make_shared_preparations(const std::vector<SharedPreparation>& preparations,
                                     const StudyPlan& plan, const std::vector<StudyCase>& cases,
                                     const CaseStore& store, const RunnerSettings& settings) {
  const auto say = [&](const std::string& line) {
    if (settings.progress)
      *settings.progress << "study " << plan.name << ": " << line << "\n" << std::flush;
  };
  const auto is_missing = [&](const SharedPreparation& p) {
    return !fs::is_directory(p.folder) && waits_for_it(p, cases, store, settings.retry_failed);
  };
  std::vector<const SharedPreparation*> missing;
  for (const auto& p : preparations) {
    if (is_missing(p)) wait_while_another_makes(p, say);
    if (is_missing(p)) missing.push_back(&p);
  }
  if (missing.empty()) return 0;
  fs::create_directories(store.folder() / "preparations");
  std::map<int, const SharedPreparation*> running;
  std::size_t next = 0, failed_cases = 0;
  const auto start = std::chrono::steady_clock::now();
  while (next < missing.size() || !running.empty()) {
    while (next < missing.size() && static_cast<int>(running.size()) < settings.workers) {
      const SharedPreparation& p = *missing[next++];
      running[spawn_child(preparation_command(p, plan, cases, settings), log_of(p))] = &p;
      say("preparation " + p.id + " started, shared by " + std::to_string(p.cases.size()) +
          " cases");
    }
    int status = 0;
    const int pid = ::waitpid(-1, &status, 0);
    if (pid < 0) throw Error("waiting for the study's preparations failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const SharedPreparation& p = *it->second;
    running.erase(it);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      say("preparation " + p.id + " done [" + format_duration(elapsed) + "]");
      continue;
    }
    failed_cases += fail_cases_of(p, status, cases, store, settings.retry_failed);
    say("preparation " + p.id + " FAILED (see " + log_of(p).string() + "); its cases fail");
  }
  return failed_cases;
}

}  // namespace spreadsim::study
