#pragma once
// What each configuration key means, in words: the one part of the key reference that the
// readers cannot tell (key_reference.hpp joins it to what they read).
#include <vector>

namespace spreadsim::keys {

struct KeyMeaning {
  const char* documents;  // the kinds of file that hold the key, space-separated
  const char* key;        // as in KeyRead::key
  const char* meaning;
  const char* derived_default = nullptr;  // where the reader's default depends on other values
};

const std::vector<KeyMeaning>& key_meanings();

}  // namespace spreadsim::keys
