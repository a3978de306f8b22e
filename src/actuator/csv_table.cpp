#include "actuator/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace spreadsim::actuator {
namespace {

std::vector<std::string> split_trimmed(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, ',');) {
    cell.erase(0, cell.find_first_not_of(" \t\r"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    cells.push_back(cell);
  }
  return cells;
}

bool is_remark(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open");
  CsvTable table;
  table.source_ = file.string();
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (is_remark(line)) continue;
    auto cells = split_trimmed(line);
    if (table.header_.empty()) {
      table.header_ = std::move(cells);
      continue;
    }
    if (cells.size() != table.header_.size())
      throw Error(table.source_ + ":" + std::to_string(number) + ": " +
                  std::to_string(cells.size()) + " cells, the header has " +
                  std::to_string(table.header_.size()));
    table.cells_.push_back(std::move(cells));
    table.line_of_row_.push_back(number);
  }
  if (table.header_.empty()) throw Error(table.source_ + ": no header line");
  return table;
}

bool CsvTable::has_column(const std::string& column) const {
  return std::find(header_.begin(), header_.end(), column) != header_.end();
}

std::size_t CsvTable::column_index(const std::string& column) const {
  const auto it = std::find(header_.begin(), header_.end(), column);
  if (it == header_.end()) throw Error(source_ + ": missing column '" + column + "'");
  return static_cast<std::size_t>(it - header_.begin());
}

std::string CsvTable::where(std::size_t row) const {
  return source_ + ":" + std::to_string(line_of_row_.at(row));
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
  const std::size_t c = column_index(column);
  std::vector<double> values(cells_.size());
  for (std::size_t r = 0; r < cells_.size(); ++r) {
    const std::string& text = cells_[r][c];
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), values[r]);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(values[r]))
      throw Error(where(r) + ": column '" + column + "': '" + text + "' is not a finite number");
  }
  return values;
}

std::vector<std::string> CsvTable::texts(const std::string& column) const {
  const std::size_t c = column_index(column);
  std::vector<std::string> values;
  values.reserve(cells_.size());
  for (const auto& row : cells_) values.push_back(row[c]);
  return values;
}

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header)
    : file_(file), out_(file) {
  if (!out_) throw Error(file.string() + ": cannot write");
  for (const auto& name : header) text(name);
  end_row();
}

CsvWriter::~CsvWriter() noexcept(false) {
  out_.close();
  if (!out_ && std::uncaught_exceptions() == 0) throw Error(file_.string() + ": write failed");
}

void CsvWriter::separate() {
  if (row_started_) out_ << ',';
  row_started_ = true;
}

CsvWriter& CsvWriter::text(const std::string& cell) {
  separate();
  out_ << cell;
  return *this;
}

CsvWriter& CsvWriter::number(double cell) {
  separate();
  if (std::isnan(cell)) return *this;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", cell);
  out_ << buffer;
  return *this;
}

void CsvWriter::end_row() {
  out_ << '\n';
  row_started_ = false;
}

}  // namespace spreadsim::actuator
