// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/recorder.hpp"

#include "behave/core/decision_text.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace behave::io {

std::string request_text(const core::ApiRequest& r) {
  using Kind = core::ApiRequest::Kind;
  nlohmann::json j{{"class", std::string(core::name(r.kind))}};
  switch (r.kind) {
    case Kind::mode:
      j["mode"] = std::string(core::name(r.mode));
      break;
    case Kind::enable:
    case Kind::disable:
      j["name"] = r.name;
      break;
    case Kind::drive:
      j["left_mm_s"] = r.left_mm_s;
      j["right_mm_s"] = r.right_mm_s;
      if (r.for_s) j["for_s"] = *r.for_s;
      break;
    default:
      break;
  }
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void Recorder::set_active(bool active) {
  active_ = active;
  if (!active_) pending_.clear();
}

void Recorder::add(oi::RecordKind kind, TimePoint at, std::span<const std::uint8_t> payload) {
  if (!active_) return;
  oi::append_record(pending_, kind, at.time_since_epoch(), payload);
}

void Recorder::from_robot(std::span<const std::uint8_t> bytes, TimePoint at) {
  add(oi::RecordKind::from_robot, at, bytes);
}

void Recorder::to_robot(std::span<const std::uint8_t> command, TimePoint at) {
  add(oi::RecordKind::to_robot, at, command);
}

void Recorder::decision(const core::ControlOutput& out, const std::vector<std::string>& names,
                        TimePoint at) {
  if (!active_) return;
  const auto text = core::decision_text(out, names);
  oi::append_record(pending_, oi::RecordKind::decision, at.time_since_epoch(), text);
}

void Recorder::request(const core::ApiRequest& r, TimePoint at) {
  if (!active_) return;
  oi::append_record(pending_, oi::RecordKind::request, at.time_since_epoch(), request_text(r));
}

std::vector<std::uint8_t> Recorder::take() {
  std::vector<std::uint8_t> out;
  out.swap(pending_);
  return out;
}

}  // namespace behave::io
