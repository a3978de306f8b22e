#include "core/csv_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace spreadsim {
namespace {

std::string trimmed(std::string text) {
  text.erase(0, text.find_first_not_of(" \t\r"));
  text.erase(text.find_last_not_of(" \t\r") + 1);
  return text;
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(trimmed(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();  // getline drops a last empty cell
  return cells;
}

const std::string utf8_byte_order_mark = "\xEF\xBB\xBF";

bool skipped(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

}  // namespace

CsvTable::CsvTable(const std::filesystem::path& file) : file_(file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open");
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    // Spreadsheets often begin a UTF-8 file with a byte order mark; it is no part of the header.
    if (number == 1 && line.rfind(utf8_byte_order_mark, 0) == 0)
      line.erase(0, utf8_byte_order_mark.size());
    if (skipped(line)) continue;
    if (header_.empty()) {
      header_ = cells_of(line);
      continue;
    }
    CsvRow row{number, cells_of(line)};
    if (row.cells.size() != header_.size())
      throw Error(where(row) + ": expected " + std::to_string(header_.size()) + " columns, found " +
                  std::to_string(row.cells.size()));
    rows_.push_back(std::move(row));
  }
  if (header_.empty()) throw Error(file.string() + ": no header row");
}

std::size_t CsvTable::column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it != header_.end()) return static_cast<std::size_t>(it - header_.begin());
  std::string present;
  for (const auto& h : header_) present += (present.empty() ? "" : ",") + h;
  throw Error(file_.string() + ": missing column '" + name + "' (columns: " + present + ")");
}

double CsvTable::number(const CsvRow& row, std::size_t column) const {
  const std::string& text = row.cells.at(column);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    throw Error(where(row) + ": column '" + header_[column] + "': '" + text +
                "' is not a finite number");
  return value;
}

std::string CsvTable::where(const CsvRow& row) const {
  return file_.string() + ":" + std::to_string(row.line);
}

std::string CsvTable::where(std::size_t row_index) const {
  return row_index < rows_.size() ? where(rows_[row_index]) : file_.string();
}

bool CsvTable::has_column(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> values;
  values.reserve(rows_.size());
  for (const CsvRow& row : rows_) values.push_back(number(row, c));
  return values;
}

std::vector<std::string> CsvTable::texts(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<std::string> values;
  values.reserve(rows_.size());
  for (const CsvRow& row : rows_) values.push_back(row.cells[c]);
  return values;
}

}  // namespace spreadsim
