#pragma once
// Errors carry where (file, line, key) and why; the CLI prints what() and exits non-zero.
#include <stdexcept>
#include <string>

namespace spreadsim {

// Any failure the user can act on: bad input, missing file, impossible value.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that started but could not finish: it went unstable, or cases of a study failed. What
// it had done (its work folder, its checkpoint) is kept.
class RunFailed : public Error {
 public:
  using Error::Error;
};

// A configuration value that is missing, of the wrong type, unknown or impossible.
class ConfigError : public Error {
 public:
  ConfigError(const std::string& file, long line, const std::string& key, const std::string& why);
  const std::string& file() const { return file_; }
  long line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& why() const { return why_; }

 private:
  std::string file_, key_, why_;
  long line_;
};

}  // namespace spreadsim
