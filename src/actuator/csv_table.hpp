#pragma once
// Small text tables with a header row, read and written: encoder traces, target lists, the
// reference study's validation table and the sweeps. Lines starting with '#' and blank lines are
// remarks; cells are trimmed.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace spreadsim::actuator {

class CsvTable {
 public:
  static CsvTable read(const std::filesystem::path& file);

  std::size_t rows() const { return cells_.size(); }
  bool has_column(const std::string& column) const;
  // Every cell of a column as a finite number; errors name the file, the line and the column.
  std::vector<double> numbers(const std::string& column) const;
  std::vector<std::string> texts(const std::string& column) const;
  // "file:line" of a data row, for messages about its content.
  std::string where(std::size_t row) const;

 private:
  std::size_t column_index(const std::string& column) const;

  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<long> line_of_row_;
};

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
