#include "io/series_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"

namespace spreadsim::io {
namespace {

// The time in the first cell of a data row, or NaN for a line that is not one.
double row_time(const std::string& line) {
  char* end = nullptr;
  const double t = std::strtod(line.c_str(), &end);
  return end != line.c_str() && *end == ',' ? t : std::nan("");
}

}  // namespace

std::string series_cell(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

SeriesFile::SeriesFile(const std::filesystem::path& file, std::ios::openmode mode)
    : file_(file), out_(file, mode) {
  if (!out_) throw Error(file.string() + ": cannot write");
}

SeriesFile SeriesFile::start(const std::filesystem::path& file, const std::string& header) {
  SeriesFile series(file, std::ios::trunc);
  series.append(header);
  return series;
}

SeriesFile SeriesFile::resume(const std::filesystem::path& file, const std::string& header,
                              double time_s) {
  std::ifstream in(file);
  std::string line, kept;
  if (!std::getline(in, line) || line != header) return start(file, header);
  kept = line + "\n";
  // Rows are written in time order; the last kept one is the checkpoint's own or before it.
  while (std::getline(in, line) && row_time(line) <= time_s) kept += line + "\n";
  in.close();
  SeriesFile series(file, std::ios::trunc);
  series.out_ << kept << std::flush;
  return series;
}

void SeriesFile::append(const std::string& row) {
  out_ << row << '\n' << std::flush;
  if (!out_) throw Error(file_.string() + ": write failed");
}

}  // namespace spreadsim::io
