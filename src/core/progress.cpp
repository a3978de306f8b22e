#include "core/progress.hpp"

#include <cstdio>

namespace spreadsim {

std::string format_duration(double seconds) {
  char text[32];
  if (seconds < 120)
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  else if (seconds < 7200)
    std::snprintf(text, sizeof text, "%.1f min", seconds / 60);
  else
    std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  return text;
}

Progress::Progress(std::string label, std::int64_t total, std::ostream* stream, double interval_s,
                   std::int64_t first)
    : label_(std::move(label)),
      total_(total),
      first_(first),
      stream_(stream),
      interval_s_(interval_s),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(std::int64_t done, const std::string& detail) {
  if (!stream_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_print_).count() < interval_s_) return;
  last_print_ = now;
  const double elapsed = elapsed_s();
  const double fraction = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  const double rate = elapsed > 0 ? static_cast<double>(done - first_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
  char line[200];
  std::snprintf(line, sizeof line, "%s: %lld/%lld (%.0f %%), %.3g/s, elapsed %s, ETA %s",
                label_.c_str(), static_cast<long long>(done), static_cast<long long>(total_),
                100.0 * fraction, rate, format_duration(elapsed).c_str(),
                format_duration(eta).c_str());
  *stream_ << line << (detail.empty() ? "" : ", ") << detail << "\n" << std::flush;
}

void Progress::finish() {
  if (stream_)
    *stream_ << label_ << ": done in " << format_duration(elapsed_s()) << "\n" << std::flush;
}

}  // namespace spreadsim
