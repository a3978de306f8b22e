#include "core/key_log.hpp"

#include <algorithm>

namespace spreadsim {

void KeyLog::note(KeyRead read) {
  const auto same = [&](const KeyRead& r) { return r.key == read.key; };
  if (std::none_of(reads_.begin(), reads_.end(), same)) reads_.push_back(std::move(read));
}

}  // namespace spreadsim
