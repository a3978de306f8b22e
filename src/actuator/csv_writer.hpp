#pragma once
// Writing the actuator's CSV tables (reading any table is core/csv_table.hpp).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace spreadsim::actuator {

// Writes a CSV file row by row; numbers with nine significant digits, NaN as an empty cell.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header);
  ~CsvWriter() noexcept(false);  // throws if the file could not be written completely
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  CsvWriter& text(const std::string& cell);
  CsvWriter& number(double cell);
  void end_row();

 private:
  void separate();

  std::filesystem::path file_;
  std::ofstream out_;
  bool row_started_ = false;
};

}  // namespace spreadsim::actuator
