// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Binds each param key to the field it sets, once, with the bounds the value must lie in:
// a key cannot drift from its field, and a bad value (NaN and infinities included) is
// refused with the key's name. The field's initial value is the default.
//
//   behave::ParamBinder bind(params);
//   bind.number("forward_mm_s", s.forward_mm_s, {.above = 0, .max = 500})
//       .integer("samples", s.samples, 1, 100)
//       .choice("side", side, {"right", "left"});
//   return bind.status();
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>

#include "behave/params.hpp"
#include "behave/result.hpp"

namespace behave {

// A number's bounds: at least `min` (or strictly more than `above`), at most `max`.
struct Bounds {
  double above = -std::numeric_limits<double>::infinity();
  double min = -std::numeric_limits<double>::max();
  double max = std::numeric_limits<double>::max();
};

class ParamBinder {
 public:
  explicit ParamBinder(const Params& params) : params_(params) {}

  ParamBinder& number(const std::string& key, double& field, Bounds b) {
    const double v = params_.number(key, field);
    if (std::isfinite(v) && v > b.above && v >= b.min && v <= b.max) {
      field = v;
    } else {
      fail(key, "must be a finite number " + range(b) + ", not " + text(v));
    }
    return *this;
  }
  ParamBinder& integer(const std::string& key, int& field, int min, int max) {
    const std::int64_t v = params_.integer(key, field);
    if (v >= min && v <= max) {
      field = static_cast<int>(v);
    } else {
      fail(key, "must be an integer in " + std::to_string(min) + ".." + std::to_string(max) +
                    ", not " + std::to_string(v));
    }
    return *this;
  }
  ParamBinder& flag(const std::string& key, bool& field) {
    field = params_.flag(key, field);
    return *this;
  }
  ParamBinder& choice(const std::string& key, std::string& field,
                      std::initializer_list<std::string_view> allowed) {
    const std::string v = params_.text(key, field);
    std::string names;
    for (auto a : allowed) {
      if (a == v) {
        field = v;
        return *this;
      }
      names += (names.empty() ? "\"" : ", \"") + std::string(a) + "\"";
    }
    fail(key, "must be one of " + names + ", not \"" + v + "\"");
    return *this;
  }
  // A rule between values already bound; `message` names the keys it concerns.
  ParamBinder& require(bool holds, const std::string& message) {
    if (!holds && error_.empty()) error_ = message;
    return *this;
  }

  Status status() const {
    if (error_.empty()) return {};
    return Error{error_};
  }

 private:
  void fail(const std::string& key, const std::string& why) {
    if (error_.empty()) error_ = key + ": " + why;  // the first; later keys are still read
  }
  static std::string text(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
  }
  static std::string range(const Bounds& b) {
    const bool has_above = b.above > -std::numeric_limits<double>::infinity();
    const bool has_max = b.max < std::numeric_limits<double>::max();
    std::string out = has_above ? "> " + text(b.above) : ">= " + text(b.min);
    if (has_max) out += " and <= " + text(b.max);
    return out;
  }

  const Params& params_;
  std::string error_;
};

}  // namespace behave
