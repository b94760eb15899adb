// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A behaviour's configuration: the `params` table of its [[behaviour]] entry, as plain
// values. The host reports any key a plugin did not read, so typos do not pass silently.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace behave {

class Params {
 public:
  using Value = std::variant<bool, std::int64_t, double, std::string>;

  void set(std::string key, Value value, std::string where = {}) {
    where_[key] = std::move(where);
    values_[std::move(key)] = std::move(value);
  }

  // Each returns the key's value, or the default when absent. A present key of the wrong
  // type is recorded as an error (see errors()) and the default is used.
  double number(const std::string& key, double fallback) const {
    if (const auto* v = find(key)) {
      if (const auto* d = std::get_if<double>(v)) return *d;
      if (const auto* i = std::get_if<std::int64_t>(v)) return static_cast<double>(*i);
      wrong_type(key, "a number");
    }
    return fallback;
  }
  std::int64_t integer(const std::string& key, std::int64_t fallback) const {
    if (const auto* v = find(key)) {
      if (const auto* i = std::get_if<std::int64_t>(v)) return *i;
      wrong_type(key, "an integer");
    }
    return fallback;
  }
  bool flag(const std::string& key, bool fallback) const {
    if (const auto* v = find(key)) {
      if (const auto* b = std::get_if<bool>(v)) return *b;
      wrong_type(key, "true or false");
    }
    return fallback;
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    if (const auto* v = find(key)) {
      if (const auto* s = std::get_if<std::string>(v)) return *s;
      wrong_type(key, "a string");
    }
    return fallback;
  }
  bool has(const std::string& key) const { return values_.contains(key); }

  // Where a key was written ("file:line:column"), for error messages.
  std::string where(const std::string& key) const {
    auto it = where_.find(key);
    return it == where_.end() ? std::string{} : it->second;
  }
  std::vector<std::string> unread_keys() const {
    std::vector<std::string> out;
    for (const auto& [key, value] : values_) {
      if (!read_.contains(key)) out.push_back(key);
    }
    return out;
  }
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  const Value* find(const std::string& key) const {
    read_.insert(key);
    auto it = values_.find(key);
    return it == values_.end() ? nullptr : &it->second;
  }
  void wrong_type(const std::string& key, const char* wanted) const {
    errors_.push_back(key + ": expected " + wanted);
  }

  std::map<std::string, Value> values_;
  std::map<std::string, std::string> where_;
  mutable std::set<std::string> read_;
  mutable std::vector<std::string> errors_;
};

}  // namespace behave
