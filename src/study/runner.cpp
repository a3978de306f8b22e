#include "study/runner.hpp"

#include <chrono>
#include <deque>
#include <map>
#include <optional>
#include <thread>

#include "core/progress.hpp"
#include "study/case_pool.hpp"

namespace spreadsim::study {
namespace {

struct Job {
  std::size_t position;
  bool resume;  // continue the case's checkpoint
};

// The cases still to run, in order; the others are counted as skipped.
std::deque<Job> jobs_to_run(const std::vector<StudyCase>& cases, const CaseStore& store,
                            bool retry_failed, std::size_t& skipped) {
  std::deque<Job> jobs;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseState state = store.state(cases[i]);
    if (state == CaseState::done || state == CaseState::running ||
        (state == CaseState::failed && !retry_failed))
      ++skipped;
    else
      // A failed case taken up again continues its last checkpoint, if it has one.
      jobs.push_back({i, store.has_checkpoint(cases[i])});
  }
  return jobs;
}

// The dispatcher's loop: keeps the local slots and the remote workers busy until every job's
// result is in, and the heartbeat of every case it has handed out fresh.
class Dispatcher {
 public:
  Dispatcher(const StudyPlan& plan, const std::vector<StudyCase>& cases, const CaseStore& store,
             const RunnerSettings& settings, RemoteWorkers* remote)
      : plan_(plan),
        cases_(cases),
        store_(store),
        settings_(settings),
        remote_(remote),
        local_(plan, cases, store, settings),
        open_workers_(remote ? remote->count() : 0) {
    jobs_ = jobs_to_run(cases, store, settings.retry_failed, report_.skipped);
    total_ = jobs_.size();
  }

  RunnerReport run() {
    auto last_heartbeat = std::chrono::steady_clock::now();
    while (!jobs_.empty() || !local_.empty() || remote_running_ > 0 || open_workers_ > 0) {
      const bool started = start_local(), reaped = reap_local(), served = serve_remote();
      if (std::chrono::steady_clock::now() - last_heartbeat > lock_heartbeat) {
        for (const auto& [position, claim] : claims_) store_.refresh(cases_[position]);
        last_heartbeat = std::chrono::steady_clock::now();
      }
      if (!started && !reaped && !served)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return report_;
  }

 private:
  // The next job whose case this runner can take; a case another runner has taken (or done)
  // since the study started is skipped.
  std::optional<Job> hand_out(const std::string& where) {
    while (!jobs_.empty()) {
      const std::size_t position = jobs_.front().position;
      jobs_.pop_front();
      const StudyCase& c = cases_[position];
      std::optional<CaseClaim> claim = store_.claim(c);
      // Without --retry-failed no job had failed when the list was made: another runner failed it.
      if (!claim || (!settings_.retry_failed && std::filesystem::exists(store_.failure_file(c)))) {
        ++report_.skipped;
        --total_;
        say(c.name + " skipped: another runner has taken it");
        continue;
      }
      claims_.emplace(position, std::move(*claim));
      const Job job{position, store_.has_checkpoint(c)};
      say(c.name + (job.resume ? " resumed" : " started") + where);
      return job;
    }
    return std::nullopt;
  }

  void record(std::size_t position, bool ok, const std::string& where, bool stopped = false) {
    const StudyCase& c = cases_[position];
    claims_.erase(position);
    if (stopped) {
      ++report_.stopped;
      say(c.name + " stopped" + where +
          "; it continues from its checkpoint when the study runs again");
      return;
    }
    ++(ok ? report_.ran : report_.failed);
    const std::size_t finished = report_.ran + report_.failed;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta =
        elapsed / static_cast<double>(finished) * static_cast<double>(total_ - finished);
    say(c.name + (ok ? " done" : " FAILED (see " + store_.failure_file(c).string() + ")") + where +
        " [" + std::to_string(finished) + "/" + std::to_string(total_) + ", " +
        format_duration(elapsed) +
        (finished < total_ ? ", ETA " + format_duration(eta) : std::string()) + "]");
  }

  bool start_local() {
    bool started = false;
    while (!local_.full()) {
      const std::optional<Job> job = hand_out("");
      if (!job) break;
      local_.start(job->position, job->resume);
      started = true;
    }
    return started;
  }

  bool reap_local() {
    const auto finished = local_.reap(false);
    if (finished) record(finished->position, finished->ok, "", finished->stopped);
    return finished.has_value();
  }

  bool serve_remote() {
    if (!remote_) return false;
    const auto message = remote_->poll();
    if (!message) return false;
    const std::string where = " on rank " + std::to_string(message->worker);
    if (message->kind == RemoteWorkers::Message::Kind::finished) {
      --remote_running_;
      record(message->position, message->ok, where);
    } else if (const std::optional<Job> job = hand_out(where)) {
      remote_->assign(message->worker, job->position, job->resume);
      ++remote_running_;
    } else {
      remote_->stop(message->worker);
      --open_workers_;
    }
    return true;
  }

  void say(const std::string& line) const {
    if (settings_.progress)
      *settings_.progress << "study " << plan_.name << ": " << line << "\n" << std::flush;
  }

  const StudyPlan& plan_;
  const std::vector<StudyCase>& cases_;
  const CaseStore& store_;
  const RunnerSettings& settings_;
  RemoteWorkers* remote_;
  CasePool local_;
  std::deque<Job> jobs_;
  std::map<std::size_t, CaseClaim> claims_;  // of the cases handed out
  std::size_t total_ = 0;
  int remote_running_ = 0, open_workers_ = 0;
  RunnerReport report_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

RunnerReport run_cases(const StudyPlan& plan, const std::vector<StudyCase>& cases,
                       const CaseStore& store, const RunnerSettings& settings,
                       RemoteWorkers* remote) {
  return Dispatcher(plan, cases, store, settings, remote).run();
}

}  // namespace spreadsim::study
