// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Reads the keys of one TOML table into typed fields, recording the first error as
// "file:line:column: key: what is wrong". Unknown keys are errors too (they are typos).
#include <toml++/toml.h>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "behave/result.hpp"

namespace behave {

struct TomlErrors {
  std::string file;
  std::string first;  // empty while there is no error
  // When set, every key asked for, by its path, with its range where the reader knows one
  // ("" otherwise): the parser's own list of what it reads, for its reference page.
  std::map<std::string, std::string>* catalogue = nullptr;
  void add(const toml::source_region& where, std::string_view key, std::string_view what);
  bool ok() const { return first.empty(); }
};

class TomlFields {
 public:
  TomlFields(const toml::table& table, std::string key_prefix, TomlErrors& errors);

  // Each reads `key` if present (leaving `out` as its default otherwise); `required`
  // makes absence an error. Integers are accepted where a float is wanted.
  TomlFields& read(std::string_view key, double& out, bool required = false);
  TomlFields& read(std::string_view key, std::int64_t& out, bool required = false);
  TomlFields& read(std::string_view key, bool& out, bool required = false);
  TomlFields& read(std::string_view key, std::string& out, bool required = false);
  // A number that must lie in [min, max].
  TomlFields& read_in(std::string_view key, double& out, double min, double max,
                      bool required = false);
  // An integer that must lie in [min, max] ("must be min..max").
  TomlFields& read_in(std::string_view key, std::int64_t& out, std::int64_t min, std::int64_t max);
  // Says what values `key` takes, for the catalogue (a reader that checks them itself).
  TomlFields& range(std::string_view key, std::string_view values);

  // A sub-table or array of tables, marked as known; nullptr when absent or mistyped.
  const toml::table* table(std::string_view key);
  const toml::array* array(std::string_view key);

  // Reports the first key nobody asked for.
  void reject_unknown_keys();

  std::string key_path(std::string_view key) const;
  // Reports `what` about `key`, at the key's value if it is there, else at the table.
  void reject(std::string_view key, std::string_view what);
  TomlErrors& errors() { return errors_; }
  const toml::table& node() const { return table_; }

 private:
  const toml::node* find(std::string_view key, bool required);

  const toml::table& table_;
  std::string prefix_;
  TomlErrors& errors_;
  std::set<std::string, std::less<>> known_;
};

// Parses a file, reporting syntax errors with their position.
Result<toml::table> parse_toml_file(const std::string& path);
// The same for text already in memory; `source` names it in errors (the fuzzers use it).
Result<toml::table> parse_toml_text(std::string_view text, const std::string& source);

}  // namespace behave
