#include "actuator/trace.hpp"

#include <cmath>

#include "actuator/csv_writer.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"

namespace spreadsim::actuator {
namespace {

constexpr double kMicrometre = 1e-6;
constexpr double kIntervalTolerance = 0.25;

// `where(r)` names sample r in an error: a CSV's file and line, or an array's index.
template <typename Where>
void check_steady_time(const std::vector<double>& time_s, Where where) {
  if (time_s.size() < 2) throw Error(where(0) + ": a trace needs at least two samples");
  const double mean_interval_s =
      (time_s.back() - time_s.front()) / static_cast<double>(time_s.size() - 1);
  for (std::size_t r = 1; r < time_s.size(); ++r) {
    const double interval_s = time_s[r] - time_s[r - 1];
    if (!(interval_s > 0.0)) throw Error(where(r) + ": time_s must increase");
    if (std::abs(interval_s - mean_interval_s) > kIntervalTolerance * mean_interval_s)
      throw Error(where(r) + ": time_s is not sampled at a steady rate (gap or jump)");
  }
}

}  // namespace

Trace read_trace(const std::filesystem::path& file) {
  const CsvTable table = CsvTable::read(file);
  if (table.row_count() == 0) throw Error(file.string() + ": no samples");
  Trace trace;
  trace.time_s = table.numbers("time_s");
  check_steady_time(trace.time_s, [&](std::size_t r) { return table.where(r); });
  for (double um : table.numbers("position_um")) trace.position_m.push_back(um * kMicrometre);
  return trace;
}

Trace trace_of(std::vector<double> time_s, std::vector<double> position_m,
               const std::string& name) {
  if (time_s.size() != position_m.size())
    throw Error(name + ": " + std::to_string(time_s.size()) + " times but " +
                std::to_string(position_m.size()) + " positions");
  check_steady_time(time_s, [&](std::size_t r) { return name + ", sample " + std::to_string(r); });
  for (std::size_t r = 0; r < position_m.size(); ++r)
    if (!std::isfinite(position_m[r]) || !std::isfinite(time_s[r]))
      throw Error(name + ", sample " + std::to_string(r) + ": not a finite number");
  return {std::move(time_s), std::move(position_m)};
}

void write_trace(const std::filesystem::path& file, const Trace& trace) {
  CsvWriter csv(file, {"time_s", "position_um"});
  for (std::size_t i = 0; i < trace.time_s.size(); ++i)
    csv.number(trace.time_s[i]).number(trace.position_m[i] / kMicrometre).end_row();
}

}  // namespace spreadsim::actuator
