#include "io/report_files.hpp"

#include <cmath>
#include <cstdio>
#include <exception>

#include "core/error.hpp"

namespace spreadsim::io {

CsvFile::CsvFile(const std::filesystem::path& file, const char* header) : file_(file), out_(file) {
  if (!out_) throw Error(file.string() + ": cannot write");
  out_ << header << "\n";
}

void CsvFile::row(std::initializer_list<double> values) {
  char buffer[40];
  bool first = true;
  for (const double v : values) {
    std::snprintf(buffer, sizeof buffer, first ? "%.9g" : ",%.9g", v);
    out_ << buffer;
    first = false;
  }
  out_ << "\n";
}

CsvFile::~CsvFile() noexcept(false) {
  out_.close();
  if (!out_ && std::uncaught_exceptions() == 0) throw Error(file_.string() + ": write failed");
}

void write_json_file(const std::filesystem::path& file, const nlohmann::json& document) {
  std::ofstream out(file);
  out << document.dump(2) << "\n";
  if (!out) throw Error(file.string() + ": write failed");
}

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void write_rows_csv(const std::filesystem::path& file, const std::vector<std::string>& columns,
                    const nlohmann::json& rows) {
  std::ofstream out(file);
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << csv_field(columns[c]);
  out << "\n";
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const nlohmann::json value = row.value(columns[c], nlohmann::json());
      out << (c ? "," : "")
          << (value.is_number()   ? value.dump()
              : value.is_string() ? csv_field(value.get<std::string>())
                                  : std::string());
    }
    out << "\n";
  }
  if (!out) throw Error(file.string() + ": write failed");
}

std::string absolute_path(const std::filesystem::path& file) {
  return std::filesystem::absolute(file).lexically_normal().string();
}

}  // namespace spreadsim::io
