#pragma once
// FNV-1a, 64 bits: a short, stable fingerprint of a text (not a checksum against tampering).
#include <cstdint>
#include <string_view>

namespace spreadsim {

constexpr std::uint64_t fnv1a_64(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return hash;
}

}  // namespace spreadsim
