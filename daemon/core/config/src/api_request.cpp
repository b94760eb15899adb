// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/api_request.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace behave::core {
namespace {

using nlohmann::json;

struct KindName {
  ApiRequest::Kind kind;
  std::string_view text;
};
constexpr KindName kinds[] = {
    {ApiRequest::Kind::status, "status"},   {ApiRequest::Kind::watch, "watch"},
    {ApiRequest::Kind::mode, "mode"},       {ApiRequest::Kind::enable, "enable"},
    {ApiRequest::Kind::disable, "disable"}, {ApiRequest::Kind::drive, "drive"},
    {ApiRequest::Kind::reload, "reload"},   {ApiRequest::Kind::stats, "stats"},
    {ApiRequest::Kind::record, "record"},   {ApiRequest::Kind::locate, "locate"}};

std::optional<double> finite_number(const json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return std::nullopt;
  const double value = it->get<double>();
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

Result<ApiRequest> read_fields(ApiRequest r, const json& j) {
  using Kind = ApiRequest::Kind;
  switch (r.kind) {
    case Kind::mode: {
      const auto it = j.find("mode");
      if (it == j.end() || !it->is_string())
        return Error{"mode: needs \"mode\": idle, auto, manual, dock or undock"};
      const auto mode = parse_mode_request(it->get<std::string>());
      if (!mode)
        return Error{"mode: unknown mode '" + it->get<std::string>() +
                     "' (idle, auto, manual, dock, undock)"};
      r.mode = *mode;
      return r;
    }
    case Kind::enable:
    case Kind::disable: {
      const auto it = j.find("name");
      if (it == j.end() || !it->is_string() || it->get<std::string>().empty()) {
        return Error{std::string(name(r.kind)) + ": needs \"name\", a behaviour's name"};
      }
      r.name = it->get<std::string>();
      return r;
    }
    case Kind::drive: {
      const auto left = finite_number(j, "left_mm_s");
      const auto right = finite_number(j, "right_mm_s");
      if (!left || !right)
        return Error{"drive: needs finite numbers \"left_mm_s\" and \"right_mm_s\""};
      if (std::abs(*left) > max_request_wheel_speed_mm_s ||
          std::abs(*right) > max_request_wheel_speed_mm_s)
        return Error{"drive: wheel speeds must be within ±500 mm/s"};
      r.left_mm_s = *left;
      r.right_mm_s = *right;
      if (j.contains("for_s")) {
        r.for_s = finite_number(j, "for_s");
        if (!r.for_s || *r.for_s <= 0 || *r.for_s > max_drive_for_s)
          return Error{"drive: \"for_s\" must be a number of seconds in (0, 60]"};
      }
      return r;
    }
    case Kind::watch: {
      if (const auto it = j.find("enable"); it != j.end()) {
        if (!it->is_boolean()) return Error{"watch: \"enable\" must be true or false"};
        r.watch_on = it->get<bool>();
      }
      if (j.contains("rate_hz")) {
        const auto rate = finite_number(j, "rate_hz");
        if (!rate || *rate <= 0 || *rate > max_request_rate_hz)
          return Error{"watch: \"rate_hz\" must be a number in (0, 1000]"};
        r.rate_hz = *rate;
      }
      return r;
    }
    case Kind::record:
      if (const auto it = j.find("enable"); it != j.end()) {
        if (!it->is_boolean()) return Error{"record: \"enable\" must be true or false"};
        r.record_on = it->get<bool>();
      }
      return r;
    default:
      return r;
  }
}

bool valid_id(const json& id) {
  return id.is_string() && id.get<std::string>().size() <= 64;
}

}  // namespace

std::string request_id(std::string_view line) {
  const json j = json::parse(line.begin(), line.end(), nullptr, false);
  if (!j.is_object()) return {};
  const auto id = j.find("id");
  return id != j.end() && valid_id(*id) ? id->get<std::string>() : std::string();
}

std::string_view name(ApiRequest::Kind kind) {
  for (const auto& k : kinds) {
    if (k.kind == kind) return k.text;
  }
  return "?";
}

Result<ApiRequest> parse_api_request(std::string_view line) {
  const json j = json::parse(line.begin(), line.end(), nullptr, false);
  if (j.is_discarded()) return Error{"not valid JSON"};
  if (!j.is_object()) return Error{"a request is a JSON object"};
  const auto cls = j.find("class");
  if (cls == j.end() || !cls->is_string()) return Error{"a request needs a \"class\" string"};
  ApiRequest r;
  if (const auto id = j.find("id"); id != j.end()) {
    if (!valid_id(*id)) return Error{"\"id\" must be a string of at most 64 characters"};
    r.id = id->get<std::string>();
  }
  const auto text = cls->get<std::string>();
  for (const auto& k : kinds) {
    if (k.text == text) {
      r.kind = k.kind;
      return read_fields(r, j);
    }
  }
  return Error{"unknown class '" + text.substr(0, 64) +
               "' (status, watch, mode, enable, disable, drive, reload, stats, record, locate)"};
}

Result<ControlRequest> to_control_request(const ApiRequest& r,
                                          std::span<const std::string> behaviour_names) {
  using Kind = ApiRequest::Kind;
  ControlRequest c;
  switch (r.kind) {
    case Kind::mode:
      c.kind = ControlRequest::Kind::mode;
      c.mode = r.mode;
      return c;
    case Kind::enable:
    case Kind::disable: {
      c.kind =
          r.kind == Kind::enable ? ControlRequest::Kind::enable : ControlRequest::Kind::disable;
      const auto it = std::find(behaviour_names.begin(), behaviour_names.end(), r.name);
      if (it == behaviour_names.end()) {
        std::string known;
        for (const auto& n : behaviour_names)
          known += (known.empty() ? "" : ", ") + n;
        return Error{"no behaviour '" + r.name + "' (" + known + ")"};
      }
      c.behaviour = static_cast<int>(it - behaviour_names.begin());
      return c;
    }
    case Kind::drive:
      c.kind = ControlRequest::Kind::drive;
      c.drive = {r.left_mm_s, r.right_mm_s};
      // The core caps it at the dead-man timeout; an hour keeps the conversion in range.
      if (r.for_s)
        c.drive_for = std::chrono::duration_cast<std::chrono::nanoseconds>(
            std::chrono::duration<double>(std::min(*r.for_s, 3600.0)));
      return c;
    case Kind::locate:
      c.kind = ControlRequest::Kind::locate;
      return c;
    default:
      return Error{"not a change"};
  }
}

}  // namespace behave::core
