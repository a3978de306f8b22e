#pragma once
// What the readers of a configuration ask of its keys, recorded while they read a document:
// `spreadsim keys` lists the keys from the readers themselves, so the reference cannot drift
// from what they accept.
#include <string>
#include <vector>

namespace spreadsim {

struct KeyRead {
  std::string key;       // dotted; the elements of an array of tables written "walls[]"
  std::string type;      // "number", "integer", "boolean", "string", "choice", "vec3", "bool3",
                         // "file", "path", "array", "table" or "array of tables"
  std::string fallback;  // the default the reader used, as TOML text; empty when it has none
  bool required = false;
  std::string allowed;  // the choices or the integer range
};

// The first read of each key, in the order the readers asked.
class KeyLog {
 public:
  void note(KeyRead read);
  const std::vector<KeyRead>& reads() const { return reads_; }

 private:
  std::vector<KeyRead> reads_;
};

}  // namespace spreadsim
