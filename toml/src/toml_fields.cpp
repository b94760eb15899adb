// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/toml/toml_fields.hpp"

#include <filesystem>
#include <sstream>

namespace behave {

void TomlErrors::add(const toml::source_region& where, std::string_view key,
                     std::string_view what) {
  if (!first.empty()) return;
  std::ostringstream out;
  // A value set from the command line (behave-sim --set) has no place in the file.
  if (where.begin.line == 0) {
    out << file << " (--set): ";
  } else {
    out << file << ':' << where.begin.line << ':' << where.begin.column << ": ";
  }
  if (!key.empty()) out << key << ": ";
  out << what;
  first = out.str();
}

TomlFields::TomlFields(const toml::table& table, std::string key_prefix, TomlErrors& errors)
    : table_(table), prefix_(std::move(key_prefix)), errors_(errors) {}

std::string TomlFields::key_path(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

const toml::node* TomlFields::find(std::string_view key, bool required) {
  known_.emplace(key);
  if (errors_.catalogue) errors_.catalogue->try_emplace(key_path(key));
  const toml::node* node = table_.get(key);
  if (!node && required) errors_.add(table_.source(), key_path(key), "missing required key");
  return node;
}

TomlFields& TomlFields::read(std::string_view key, double& out, bool required) {
  if (const auto* node = find(key, required)) {
    if (auto v = node->value<double>(); v && (node->is_floating_point() || node->is_integer())) {
      out = *v;
    } else {
      errors_.add(node->source(), key_path(key), "expected a number");
    }
  }
  return *this;
}

TomlFields& TomlFields::read(std::string_view key, std::int64_t& out, bool required) {
  if (const auto* node = find(key, required)) {
    if (auto v = node->as_integer()) {
      out = v->get();
    } else {
      errors_.add(node->source(), key_path(key), "expected an integer");
    }
  }
  return *this;
}

TomlFields& TomlFields::read(std::string_view key, bool& out, bool required) {
  if (const auto* node = find(key, required)) {
    if (auto v = node->as_boolean()) {
      out = v->get();
    } else {
      errors_.add(node->source(), key_path(key), "expected true or false");
    }
  }
  return *this;
}

TomlFields& TomlFields::read(std::string_view key, std::string& out, bool required) {
  if (const auto* node = find(key, required)) {
    if (auto v = node->as_string()) {
      out = v->get();
    } else {
      errors_.add(node->source(), key_path(key), "expected a string");
    }
  }
  return *this;
}

TomlFields& TomlFields::range(std::string_view key, std::string_view values) {
  if (errors_.catalogue) (*errors_.catalogue)[key_path(key)] = values;
  return *this;
}

TomlFields& TomlFields::read_in(std::string_view key, std::int64_t& out, std::int64_t min,
                                std::int64_t max) {
  std::int64_t value = out;
  read(key, value);
  const std::string values = std::to_string(min) + ".." + std::to_string(max);
  range(key, values);
  if (table_.get(key) && (value < min || value > max))
    errors_.add(table_.get(key)->source(), key_path(key), "must be " + values);
  else
    out = value;
  return *this;
}

TomlFields& TomlFields::read_in(std::string_view key, double& out, double min, double max,
                                bool required) {
  double value = out;
  read(key, value, required);
  if (errors_.catalogue) {  // formatted only when someone asks for the list
    std::ostringstream values;
    values << min << ".." << max;
    range(key, values.str());
  }
  // Written so that nan (which compares false with everything) fails it too.
  if (table_.get(key) && !(value >= min && value <= max)) {
    std::ostringstream what;
    what << "must be a finite number between " << min << " and " << max << ", not " << value;
    errors_.add(table_.get(key)->source(), key_path(key), what.str());
  } else {
    out = value;
  }
  return *this;
}

const toml::table* TomlFields::table(std::string_view key) {
  const auto* node = find(key, false);
  if (!node) return nullptr;
  if (!node->is_table()) errors_.add(node->source(), key_path(key), "expected a table");
  return node->as_table();
}

const toml::array* TomlFields::array(std::string_view key) {
  const auto* node = find(key, false);
  if (!node) return nullptr;
  if (!node->is_array()) errors_.add(node->source(), key_path(key), "expected an array");
  return node->as_array();
}

void TomlFields::reject_unknown_keys() {
  for (const auto& [key, node] : table_) {
    (void)node;
    if (!known_.contains(key.str())) {
      errors_.add(key.source(), key_path(key.str()), "unknown key");
      return;
    }
  }
}

namespace {
Error parse_failure(const std::string& source, const toml::parse_error& e) {
  std::ostringstream out;
  const auto& where = e.source();
  out << source << ':' << where.begin.line << ':' << where.begin.column << ": " << e.description();
  return Error{out.str()};
}
}  // namespace

Result<toml::table> parse_toml_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return Error{path + ": no such file"};
  if (!std::filesystem::is_regular_file(status)) return Error{path + ": not a regular file"};
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    return parse_failure(path, e);
  }
}

Result<toml::table> parse_toml_text(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    return parse_failure(source, e);
  }
}

void TomlFields::reject(std::string_view key, std::string_view what) {
  const toml::node* value = table_.get(key);
  errors_.add(value ? value->source() : table_.source(), key_path(key), what);
}

}  // namespace behave
