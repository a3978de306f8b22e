#include "core/config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim {
namespace {

std::string source_of(const toml::node& node, const std::string& fallback) {
  const auto& path = node.source().path;
  return path ? *path : fallback;
}

const char* type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

std::vector<std::string> split_dotted(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream stream(key);
  for (std::string part; std::getline(stream, part, '.');) parts.push_back(part);
  return parts;
}

void collect_unknown(const toml::node& node, const std::string& path,
                     const std::set<std::string>& used, const std::string& source,
                     std::vector<std::pair<const toml::node*, std::string>>& unknown) {
  if (const auto* table = node.as_table()) {
    if (table->empty() && !path.empty() && !used.count(path)) unknown.emplace_back(&node, path);
    for (const auto& [key, child] : *table) {
      const std::string child_path =
          path.empty() ? std::string(key.str()) : path + "." + std::string(key.str());
      collect_unknown(child, child_path, used, source, unknown);
    }
    return;
  }
  if (const auto* array = node.as_array(); array && array->is_array_of_tables()) {
    for (std::size_t i = 0; i < array->size(); ++i)
      collect_unknown(*array->get(i), path + "[" + std::to_string(i) + "]", used, source, unknown);
    return;
  }
  if (!used.count(path)) unknown.emplace_back(&node, path);
}

// Values of `over` replace those of `base`; tables merge key by key.
void merge_into(toml::table& base, const toml::table& over) {
  for (const auto& [key, node] : over) {
    auto* existing = base.get(key);
    if (existing && existing->is_table() && node.is_table())
      merge_into(*existing->as_table(), *node.as_table());
    else
      base.insert_or_assign(key, node);
  }
}

toml::table parse_with_bases(const std::filesystem::path& file, int depth) {
  if (!std::filesystem::exists(file)) throw Error(file.string() + ": no such file");
  if (std::filesystem::is_directory(file))
    throw Error(file.string() + ": is a folder, not a scenario file");
  toml::table table;
  try {
    table = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw ConfigError(file.string(), e.source().begin.line, "",
                      "invalid TOML: " + std::string(e.description()));
  }
  const toml::node* extends = table.get("extends");
  if (!extends) return table;
  const auto line = static_cast<long>(extends->source().begin.line);
  if (!extends->is_string())
    throw ConfigError(file.string(), line, "extends", "expected the file name of a base scenario");
  if (depth >= 8)
    throw ConfigError(file.string(), line, "extends", "more than 8 levels of extends (a cycle?)");
  const std::filesystem::path base_file =
      std::filesystem::absolute(file).parent_path() / std::string(*extends->value<std::string>());
  if (!std::filesystem::exists(base_file))
    throw ConfigError(file.string(), line, "extends",
                      "base scenario not found: " + base_file.string());
  if (std::filesystem::is_directory(base_file))
    throw ConfigError(file.string(), line, "extends",
                      base_file.string() + " is a folder; name the base scenario's .toml file");
  toml::table merged = parse_with_bases(base_file, depth + 1);
  table.erase("extends");
  merge_into(merged, table);
  return merged;
}

// A key of an array's element without its index: "walls[2].normal" is "walls[].normal".
std::string without_indices(const std::string& key) {
  std::string out;
  for (std::size_t i = 0; i < key.size(); ++i) {
    out += key[i];
    if (key[i] == '[')
      while (i + 1 < key.size() && key[i + 1] != ']') ++i;
  }
  return out;
}

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

std::string range_text(long min, long max) {
  return "from " + std::to_string(min) + " to " + std::to_string(max);
}

std::string quoted(const std::string& text) {
  return text.empty() ? "" : "\"" + text + "\"";
}

std::string choice_list(const std::vector<std::string>& choices) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
  return list;
}

}  // namespace

ConfigDocument ConfigDocument::from_file(const std::filesystem::path& file) {
  ConfigDocument doc;
  doc.source_name_ = file.string();
  doc.base_dir_ = std::filesystem::absolute(file).parent_path();
  doc.table_ = std::make_shared<toml::table>(parse_with_bases(file, 0));
  doc.used_keys_ = std::make_shared<std::set<std::string>>();
  return doc;
}

ConfigDocument ConfigDocument::from_string(std::string_view text, std::string source_name) {
  ConfigDocument doc;
  doc.source_name_ = std::move(source_name);
  doc.base_dir_ = std::filesystem::current_path();
  try {
    doc.table_ = std::make_shared<toml::table>(toml::parse(text, doc.source_name_));
  } catch (const toml::parse_error& e) {
    throw ConfigError(doc.source_name_, e.source().begin.line, "",
                      "invalid TOML: " + std::string(e.description()));
  }
  doc.used_keys_ = std::make_shared<std::set<std::string>>();
  return doc;
}

void ConfigDocument::apply_override(const std::string& assignment) {
  const auto equals = assignment.find('=');
  const std::string origin = "--set " + assignment;
  if (equals == std::string::npos || equals == 0)
    throw ConfigError(origin, 0, "", "expected key=value");
  const std::string key = assignment.substr(0, equals);
  const std::string value = assignment.substr(equals + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + value, origin);
  } catch (const toml::parse_error&) {
    parsed = toml::parse("value = \"\"\"" + value + "\"\"\"", origin);  // a bare word
  }
  toml::node* target = table_.get();
  const auto parts = split_dotted(key);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (auto* table = target->as_table()) {
      auto* next = table->get(parts[i]);
      if (!next) next = &table->insert_or_assign(parts[i], toml::table{}).first->second;
      target = next;
    } else if (auto* array = target->as_array()) {
      const bool digits =
          !parts[i].empty() && std::all_of(parts[i].begin(), parts[i].end(), [](char c) {
            return std::isdigit(static_cast<unsigned char>(c));
          });
      const std::size_t index = digits ? std::stoul(parts[i]) : array->size();
      if (index >= array->size()) throw ConfigError(origin, 0, key, "no element " + parts[i]);
      target = array->get(index);
    }
    if (!target->is_table() && !target->is_array())
      throw ConfigError(origin, 0, key, "'" + parts[i] + "' is not a table");
  }
  auto* table = target->as_table();
  if (!table) throw ConfigError(origin, 0, key, "cannot set an array element");
  // Moved, not copied: the node keeps its source ("--set ...") for error messages.
  table->insert_or_assign(parts.back(), std::move(*parsed.get("value")));
}

std::string ConfigDocument::to_toml() const {
  std::ostringstream text;
  text << *table_ << "\n";
  return text.str();
}

void ConfigDocument::remove_key(const std::string& dotted_key) {
  const std::string origin = "--unset " + dotted_key;
  const auto parts = split_dotted(dotted_key);
  toml::table* table = table_.get();
  for (std::size_t i = 0; i + 1 < parts.size() && table; ++i) {
    toml::node* next = table->get(parts[i]);
    table = next ? next->as_table() : nullptr;
  }
  if (!table || !table->contains(parts.back()))
    throw ConfigError(origin, 0, dotted_key,
                      "the scenario does not set this key, so there is nothing to unset");
  table->erase(parts.back());
}

ConfigSection ConfigDocument::root() {
  return ConfigSection(*this, table_.get(), "");
}

void ConfigDocument::reject_unknown_keys() const {
  std::vector<std::pair<const toml::node*, std::string>> unknown;
  collect_unknown(*table_, "", *used_keys_, source_name_, unknown);
  if (unknown.empty()) return;
  const auto& [node, path] = unknown.front();
  throw ConfigError(source_of(*node, source_name_), node->source().begin.line, path,
                    "unknown key (misspelt, or not used by this scenario type)");
}

std::string ConfigSection::full_key(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

void ConfigSection::fail(const std::string& key, const std::string& why) const {
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  const toml::node* anchor = node ? node : static_cast<const toml::node*>(table_);
  const std::string file = anchor ? source_of(*anchor, doc_->source_name_) : doc_->source_name_;
  const long line = anchor ? static_cast<long>(anchor->source().begin.line) : 0;
  throw ConfigError(file, line, full_key(key), why);
}

void ConfigSection::note(const std::string& key, const char* type, std::string fallback,
                         bool required, std::string allowed) const {
  if (doc_->key_log_)
    doc_->key_log_->note(
        {without_indices(full_key(key)), type, std::move(fallback), required, std::move(allowed)});
}

const toml::node* ConfigSection::lookup(const std::string& key) const {
  if (!table_) return nullptr;
  const toml::node* node = table_->get(key);
  if (node) doc_->used_keys_->insert(full_key(key));
  return node;
}

bool ConfigSection::has(const std::string& key) const {
  return table_ && table_->contains(key);
}

void ConfigSection::mark_all_used() const {
  if (!table_) return;
  const std::function<void(const toml::table&, const std::string&)> mark =
      [&](const toml::table& t, const std::string& prefix) {
        for (const auto& [key, node] : t) {
          const std::string path =
              prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
          doc_->used_keys_->insert(path);
          if (const auto* sub = node.as_table()) mark(*sub, path);
          if (const auto* array = node.as_array())
            for (std::size_t i = 0; i < array->size(); ++i)
              if (const auto* element = array->get(i)->as_table()) {
                const std::string at = path + "[" + std::to_string(i) + "]";
                doc_->used_keys_->insert(at);
                mark(*element, at);
              }
        }
      };
  doc_->used_keys_->insert(prefix_);
  mark(*table_, prefix_);
}

double ConfigSection::as_number(const std::string& key, const toml::node& node) const {
  if (!node.is_number()) fail(key, std::string("expected a number, got ") + type_name(node));
  const double value = *node.value<double>();
  if (!std::isfinite(value)) fail(key, "must be a finite number, got " + format_number(value));
  return value;
}

double ConfigSection::number(const std::string& key, double fallback) const {
  note(key, "number", number_text(fallback), false);
  return optional_number(key).value_or(fallback);
}

std::optional<double> ConfigSection::optional_number(const std::string& key) const {
  note(key, "number", "", false);
  const toml::node* node = lookup(key);
  if (!node) return std::nullopt;
  return as_number(key, *node);
}

double ConfigSection::required_number(const std::string& key) const {
  note(key, "number", "", true);
  const toml::node* node = lookup(key);
  if (!node) fail(key, "required number is missing");
  return as_number(key, *node);
}

long ConfigSection::integer(const std::string& key, long fallback, long min, long max) const {
  note(key, "integer", std::to_string(fallback), false, range_text(min, max));
  const toml::node* node = lookup(key);
  if (!node) return fallback;
  if (!node->is_integer()) fail(key, std::string("expected an integer, got ") + type_name(*node));
  const std::int64_t value = *node->value<std::int64_t>();
  if (value < min || value > max)
    fail(key, "must be an integer from " + std::to_string(min) + " to " + std::to_string(max) +
                  ", got " + std::to_string(value));
  return static_cast<long>(value);
}

long ConfigSection::required_integer(const std::string& key, long min, long max) const {
  note(key, "integer", "", true, range_text(min, max));
  if (!has(key)) fail(key, "required integer is missing");
  return integer(key, 0, min, max);
}

bool ConfigSection::boolean(const std::string& key, bool fallback) const {
  note(key, "boolean", fallback ? "true" : "false", false);
  const toml::node* node = lookup(key);
  if (!node) return fallback;
  if (!node->is_boolean())
    fail(key, std::string("expected true or false, got ") + type_name(*node));
  return *node->value<bool>();
}

std::string ConfigSection::string(const std::string& key, const std::string& fallback) const {
  note(key, "string", quoted(fallback), false);
  const toml::node* node = lookup(key);
  if (!node) return fallback;
  if (!node->is_string()) fail(key, std::string("expected a string, got ") + type_name(*node));
  return *node->value<std::string>();
}

std::string ConfigSection::choice(const std::string& key, const std::string& fallback,
                                  const std::vector<std::string>& choices) const {
  const std::string list = choice_list(choices);
  note(key, "choice", quoted(fallback), false, list);
  const std::string value = string(key, fallback);
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  fail(key, "\"" + value + "\" is not one of " + list);
}

std::string ConfigSection::required_choice(const std::string& key,
                                           const std::vector<std::string>& choices) const {
  const std::string list = choice_list(choices);
  note(key, "choice", "", true, list);
  if (!lookup(key)) fail(key, "required, one of " + list);
  const std::string value = string(key, "");
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  fail(key, "\"" + value + "\" is not one of " + list);
}

Vec3 ConfigSection::vec3(const std::string& key, const Vec3& fallback) const {
  note(key, "vec3",
       "[" + number_text(fallback.x) + ", " + number_text(fallback.y) + ", " +
           number_text(fallback.z) + "]",
       false);
  const toml::node* node = lookup(key);
  if (!node) return fallback;
  const auto* array = node->as_array();
  if (!array || array->size() != 3 ||
      !std::all_of(array->begin(), array->end(), [](const toml::node& n) { return n.is_number(); }))
    fail(key, "expected an array of three numbers");
  const Vec3 value{*array->get(0)->value<double>(), *array->get(1)->value<double>(),
                   *array->get(2)->value<double>()};
  if (!std::isfinite(value.x) || !std::isfinite(value.y) || !std::isfinite(value.z))
    fail(key, "expected three finite numbers");
  return value;
}

Vec3 ConfigSection::required_vec3(const std::string& key) const {
  note(key, "vec3", "", true);
  if (!has(key)) fail(key, "required array of three numbers is missing");
  return vec3(key, {});
}

std::array<bool, 3> ConfigSection::bool3(const std::string& key,
                                         const std::array<bool, 3>& fallback) const {
  const auto text = [](bool b) { return b ? std::string("true") : std::string("false"); };
  note(key, "bool3",
       "[" + text(fallback[0]) + ", " + text(fallback[1]) + ", " + text(fallback[2]) + "]", false);
  const toml::node* node = lookup(key);
  if (!node) return fallback;
  const auto* array = node->as_array();
  if (!array || array->size() != 3 ||
      !std::all_of(array->begin(), array->end(),
                   [](const toml::node& n) { return n.is_boolean(); }))
    fail(key, "expected an array of three booleans");
  return {*array->get(0)->value<bool>(), *array->get(1)->value<bool>(),
          *array->get(2)->value<bool>()};
}

std::filesystem::path ConfigSection::path(const std::string& key,
                                          const std::string& fallback) const {
  note(key, "path", quoted(fallback), false);
  const std::filesystem::path value = string(key, fallback);
  if (value.is_absolute()) return value;
  // Relative to the file the value was written in (a base scenario may live elsewhere).
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  const auto& source = node ? node->source().path : nullptr;
  if (source && std::filesystem::is_regular_file(*source))
    return std::filesystem::absolute(*source).parent_path() / value;
  return doc_->base_dir() / value;
}

std::filesystem::path ConfigSection::existing_file(const std::string& key) const {
  note(key, "file", "", true);
  if (!has(key)) fail(key, "required file name is missing");
  const auto file = path(key, "");
  if (!std::filesystem::is_regular_file(file)) fail(key, "file not found: " + file.string());
  return file;
}

const toml::array* ConfigSection::array(const std::string& key) const {
  note(key, "array", "", false);
  const toml::node* node = lookup(key);
  if (node && !node->is_array())
    fail(key, std::string("expected an array, got ") + type_name(*node));
  return node ? node->as_array() : nullptr;
}

ConfigSection ConfigSection::section(const std::string& key) const {
  note(key, "table", "", false);
  const toml::node* node = lookup(key);
  if (node && !node->is_table())
    fail(key, std::string("expected a table, got ") + type_name(*node));
  return ConfigSection(*doc_, node ? const_cast<toml::table*>(node->as_table()) : nullptr,
                       full_key(key));
}

std::vector<ConfigSection> ConfigSection::table_array(const std::string& key) const {
  note(key, "array of tables", "", false);
  const toml::node* node = lookup(key);
  std::vector<ConfigSection> sections;
  if (!node) return sections;
  auto* array = const_cast<toml::array*>(node->as_array());
  if (!array || (!array->empty() && !array->is_array_of_tables()))
    fail(key, "expected an array of tables ([[" + key + "]])");
  for (std::size_t i = 0; i < array->size(); ++i)
    sections.push_back(ConfigSection(*doc_, array->get(i)->as_table(),
                                     full_key(key) + "[" + std::to_string(i) + "]"));
  return sections;
}

}  // namespace spreadsim
