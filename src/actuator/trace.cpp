#include "actuator/trace.hpp"

#include <cmath>

#include "actuator/csv_writer.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"

namespace spreadsim::actuator {
namespace {

constexpr double kMicrometre = 1e-6;
constexpr double kIntervalTolerance = 0.25;

void check_steady_time(const std::vector<double>& time_s, const CsvTable& table) {
  if (time_s.size() < 2) throw Error(table.where(0) + ": a trace needs at least two samples");
  const double mean_interval_s =
      (time_s.back() - time_s.front()) / static_cast<double>(time_s.size() - 1);
  for (std::size_t r = 1; r < time_s.size(); ++r) {
    const double interval_s = time_s[r] - time_s[r - 1];
    if (!(interval_s > 0.0)) throw Error(table.where(r) + ": time_s must increase");
    if (std::abs(interval_s - mean_interval_s) > kIntervalTolerance * mean_interval_s)
      throw Error(table.where(r) + ": time_s is not sampled at a steady rate (gap or jump)");
  }
}

}  // namespace

Trace read_trace(const std::filesystem::path& file) {
  const CsvTable table = CsvTable::read(file);
  if (table.row_count() == 0) throw Error(file.string() + ": no samples");
  Trace trace;
  trace.time_s = table.numbers("time_s");
  check_steady_time(trace.time_s, table);
  for (double um : table.numbers("position_um")) trace.position_m.push_back(um * kMicrometre);
  return trace;
}

void write_trace(const std::filesystem::path& file, const Trace& trace) {
  CsvWriter csv(file, {"time_s", "position_um"});
  for (std::size_t i = 0; i < trace.time_s.size(); ++i)
    csv.number(trace.time_s[i]).number(trace.position_m[i] / kMicrometre).end_row();
}

}  // namespace spreadsim::actuator
