#pragma once
// Progress lines with an ETA for long loops, printed at most every `interval_s` seconds.
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace spreadsim {

// "45 s", "3.2 min", "2.5 h".
std::string format_duration(double seconds);

class Progress {
 public:
  // A null stream silences the reporter. `first`: the count already done when the clock starts
  // (a restarted run), so that rate and ETA count only this session's work.
  Progress(std::string label, std::int64_t total, std::ostream* stream, double interval_s = 2.0,
           std::int64_t first = 0);
  // `detail` is appended to the line (a stage, the simulated time).
  void update(std::int64_t done, const std::string& detail = "");
  void finish();
  double elapsed_s() const;

 private:
  std::string label_;
  std::int64_t total_, first_;
  std::ostream* stream_;
  double interval_s_;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace spreadsim
