#include "actuator/csv_writer.hpp"

#include <cmath>
#include <cstdio>
#include <exception>

#include "core/error.hpp"

namespace spreadsim::actuator {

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
