#include "core/error.hpp"

namespace spreadsim {
namespace {
std::string locate(const std::string& file, long line, const std::string& key,
                   const std::string& why) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  if (!key.empty()) where += ": key '" + key + "'";
  return where + ": " + why;
}
}  // namespace

ConfigError::ConfigError(const std::string& file, long line, const std::string& key,
                         const std::string& why)
    : Error(locate(file, line, key, why)), file_(file), key_(key), why_(why), line_(line) {}

}  // namespace spreadsim
