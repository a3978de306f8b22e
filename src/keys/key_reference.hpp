#pragma once
// The reference of every key spreadsim's configuration files take: each reader is run over
// probe files and records what it asks for (type, default, range, choices), and the meanings are
// joined to that record. `spreadsim keys` prints it; docs/reference/keys.md is its output.
#include <string>
#include <vector>

#include "core/key_log.hpp"

namespace spreadsim::keys {

struct KeyEntry {
  std::string document;  // "scenario", "explicit", "study" or "spring-sets"
  KeyRead read;
  std::string unit;  // from the key's name: "mm" for width_mm
  std::string meaning;
  std::string shown_default;
};

struct KeyReference {
  std::vector<KeyEntry> entries;
  std::vector<std::string> unexplained;      // "document: key" read by a reader, with no meaning
  std::vector<std::string> unused_meanings;  // "document: key" explained, read by no reader
};

KeyReference key_reference();

// The unit a key's name ends in, or "" (friction, seed, normal).
std::string unit_of(const std::string& key);

// The reference as Markdown: all of it, one kind of file ("study"), or one table ("tool") of
// every kind that has it. An unknown section is an error naming those there are.
std::string markdown(const KeyReference& reference, const std::string& section = "");

}  // namespace spreadsim::keys
