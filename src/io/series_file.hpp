#pragma once
// A CSV time series written row by row, the time in its first column, flushed as it goes so that
// a killed run keeps what it wrote; continued from a checkpoint by dropping the rows after the
// checkpoint's time, which the run writes again.
#include <filesystem>
#include <fstream>
#include <string>

namespace spreadsim::io {

class SeriesFile {
 public:
  // A new file at `file` with its header row.
  static SeriesFile start(const std::filesystem::path& file, const std::string& header);
  // Continues `file` from a checkpoint at `time_s`. A file that is missing or has another header
  // starts afresh.
  static SeriesFile resume(const std::filesystem::path& file, const std::string& header,
                           double time_s);

  void append(const std::string& row);  // without its newline

 private:
  SeriesFile(const std::filesystem::path& file, std::ios::openmode mode);
  std::filesystem::path file_;
  std::ofstream out_;
};

// A number as a cell: nine significant digits.
std::string series_cell(double value);

}  // namespace spreadsim::io
