#pragma once
// Reading TOML configuration with errors that name file, line, key and why, defaults that are
// recorded, and a final check that every key in the file was understood.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/key_log.hpp"
#include "core/vec3.hpp"

namespace spreadsim {

class ConfigSection;

// A parsed TOML document plus the bookkeeping of which keys were read.
class ConfigDocument {
 public:
  // A file may start from another: `extends = "base.toml"` (relative to the file) reads the
  // base first and lets this file's keys replace its values, table by table. Errors still name
  // the file and line each value came from.
  static ConfigDocument from_file(const std::filesystem::path& file);
  static ConfigDocument from_string(std::string_view text, std::string source_name);

  // Applies `dotted.key=value`; the value is TOML (`1e-3`, `true`, `[0,0,1]`, `"x"`) and an
  // unquoted word is taken as a string. Intermediate tables are created as needed.
  void apply_override(const std::string& assignment);
  // Removes `dotted.key` (a table key, not an array element), so that its default applies; a
  // key the document does not hold is an error, as a misspelt one would be.
  void remove_key(const std::string& dotted_key);

  // The document as TOML text, overrides and removals applied; not resolved (the defaults are
  // what a run's scenario.toml adds).
  std::string to_toml() const;

  ConfigSection root();
  // Throws ConfigError for the first key that no reader asked for.
  void reject_unknown_keys() const;
  // Records every key the readers ask for, with its type and default, into `log`.
  void log_reads(std::shared_ptr<KeyLog> log) { key_log_ = std::move(log); }
  // Folder that relative paths in the file are relative to.
  const std::filesystem::path& base_dir() const { return base_dir_; }
  const std::string& source_name() const { return source_name_; }

 private:
  friend class ConfigSection;
  ConfigDocument() = default;
  std::shared_ptr<toml::table> table_;
  std::shared_ptr<std::set<std::string>> used_keys_;
  std::shared_ptr<KeyLog> key_log_;  // null unless the reads are listed
  std::filesystem::path base_dir_;
  std::string source_name_;
};

// One table of the document, addressed by its dotted path. Every accessor marks its key used.
// Every number read is finite: NaN and infinity are errors at their key, whatever the reader.
class ConfigSection {
 public:
  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double required_number(const std::string& key) const;
  std::optional<double> optional_number(const std::string& key) const;
  // An integer from `min` to `max`; anything else (a float, a value out of range) is an error
  // naming the range.
  long integer(const std::string& key, long fallback, long min, long max) const;
  long required_integer(const std::string& key, long min, long max) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  // One of `choices`; anything else is an error listing them.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) const;
  std::string required_choice(const std::string& key,
                              const std::vector<std::string>& choices) const;
  Vec3 vec3(const std::string& key, const Vec3& fallback) const;
  Vec3 required_vec3(const std::string& key) const;
  std::array<bool, 3> bool3(const std::string& key, const std::array<bool, 3>& fallback) const;
  // A path relative to the document's folder; must name an existing file.
  std::filesystem::path existing_file(const std::string& key) const;
  std::filesystem::path path(const std::string& key, const std::string& fallback) const;
  // An array of any values, or null when absent.
  const toml::array* array(const std::string& key) const;

  // A sub-table (empty if absent) and an array of tables (empty if absent).
  ConfigSection section(const std::string& key) const;
  std::vector<ConfigSection> table_array(const std::string& key) const;

  // The table itself (null for an absent section), for readers of free-form tables.
  const toml::table* raw_table() const { return table_; }
  // Marks every key below this section as read (its reader checks them itself).
  void mark_all_used() const;

  // Throws ConfigError at this key's line.
  [[noreturn]] void fail(const std::string& key, const std::string& why) const;
  std::string full_key(const std::string& key) const;

 private:
  friend class ConfigDocument;
  ConfigSection(const ConfigDocument& doc, toml::table* table, std::string prefix)
      : doc_(&doc), table_(table), prefix_(std::move(prefix)) {}
  const toml::node* lookup(const std::string& key) const;
  double as_number(const std::string& key, const toml::node& node) const;
  // Tells the document's key log, if any, what this reader asks of `key`.
  void note(const std::string& key, const char* type, std::string fallback, bool required,
            std::string allowed = "") const;

  const ConfigDocument* doc_;
  toml::table* table_;  // null for an absent section
  std::string prefix_;
};

}  // namespace spreadsim
