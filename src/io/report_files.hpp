#pragma once
// The small writers every report shares: CSV tables of numbers and JSON documents. Errors name
// the file.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spreadsim::io {

// A CSV file with a header, one row of numbers (9 significant digits) at a time. The destructor
// reports a failed write unless an exception is already on its way.
class CsvFile {
 public:
  CsvFile(const std::filesystem::path& file, const char* header);
  void row(std::initializer_list<double> values);
  ~CsvFile() noexcept(false);
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

// Pretty-printed (indent 2) with a final newline.
void write_json_file(const std::filesystem::path& file, const nlohmann::json& document);

// JSON has no NaN: quantities that do not exist (no peak in the band) are null.
nlohmann::json finite_or_null(double value);

// A CSV cell: the text as it is, or quoted (quotes doubled) when it holds a comma, quote or
// newline.
std::string csv_field(const std::string& text);
// One row per JSON object, the given columns in order: numbers as JSON writes them, text as
// csv_field, anything else (null, absent) empty. Throws naming the file when writing fails.
void write_rows_csv(const std::filesystem::path& file, const std::vector<std::string>& columns,
                    const nlohmann::json& rows);

// The absolute, normalised path, as the JSON reports record input files.
std::string absolute_path(const std::filesystem::path& file);

}  // namespace spreadsim::io
