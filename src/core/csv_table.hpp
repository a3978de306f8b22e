#pragma once
// Small comma-separated tables with a header row, as the reference data, calibration curves and
// run summaries come: lines starting with '#' and blank lines are skipped, cells are trimmed.
// Every error names the file and, for a cell, the line and the column.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace spreadsim {

struct CsvRow {
  long line = 0;  // 1-based line in the file
  std::vector<std::string> cells;
};

class CsvTable {
 public:
  // Throws spreadsim::Error for a missing file, no header, or a row of the wrong width.
  explicit CsvTable(const std::filesystem::path& file);
  static CsvTable read(const std::filesystem::path& file) { return CsvTable(file); }

  const std::filesystem::path& file() const { return file_; }
  const std::vector<std::string>& header() const { return header_; }
  const std::vector<CsvRow>& rows() const { return rows_; }

  // Index of a header name; throws naming the columns the file has.
  std::size_t column(const std::string& name) const;
  // The cell as a finite number; throws "file:line: column 'name': 'text' is not a finite number".
  double number(const CsvRow& row, std::size_t column) const;
  std::string where(const CsvRow& row) const;

  // Column-wise access, for tables read whole: a column's cells as finite numbers or as text.
  std::size_t row_count() const { return rows_.size(); }
  bool has_column(const std::string& name) const;
  std::vector<double> numbers(const std::string& name) const;
  std::vector<std::string> texts(const std::string& name) const;
  // "file:line" of the data row with this index (the file alone if there is none).
  std::string where(std::size_t row_index) const;

 private:
  std::filesystem::path file_;
  std::vector<std::string> header_;
  std::vector<CsvRow> rows_;
};

}  // namespace spreadsim
