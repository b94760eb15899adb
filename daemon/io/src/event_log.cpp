// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/event_log.hpp"

#include "behave/io/log.hpp"

namespace behave::io {
namespace {

std::string_view event_name(core::EventKind kind) {
  switch (kind) {
    case core::EventKind::mode_changed:
      return "mode_changed";
    case core::EventKind::docked:
      return "docked";
    case core::EventKind::undocked:
      return "undocked";
    case core::EventKind::contact_lost:
      return "contact_lost";
    case core::EventKind::quarantined:
      return "quarantined";
    case core::EventKind::stale_sensors:
      return "stale_sensors";
    case core::EventKind::sensors_fresh:
      return "sensors_fresh";
    case core::EventKind::safety_hold:
      return "safety_hold";
  }
  return "?";
}

}  // namespace

std::string EventLog::behaviour_name(int index) const {
  return index >= 0 && static_cast<std::size_t>(index) < names_.size()
             ? names_[static_cast<std::size_t>(index)]
             : "none";
}

void EventLog::tick(const core::ControlOutput& out, const StatusSnapshot& status) {
  for (const auto& e : out.events) {
    nlohmann::json event{{"class", "EVENT"},
                         {"event", std::string(event_name(e.kind))},
                         {"mode", std::string(core::name(out.mode))}};
    if (e.index >= 0) event["behaviour"] = behaviour_name(e.index);
    api_.broadcast(event);
    switch (e.kind) {
      case core::EventKind::mode_changed:
        spdlog::info("mode: {}", core::name(out.mode));
        notifier_.status(std::string("mode ") + std::string(core::name(out.mode)));
        break;
      case core::EventKind::docked:
        spdlog::info("docked: on powered contacts, Passive, charging");
        break;
      case core::EventKind::undocked:
        spdlog::info("undocked");
        break;
      case core::EventKind::contact_lost:
        spdlog::warn("dock contact lost without an undock request: resuming docking");
        break;
      case core::EventKind::quarantined: {
        std::string reason = "see status";
        if (e.index >= 0 && static_cast<std::size_t>(e.index) < status.behaviour_count) {
          reason = status.behaviours[static_cast<std::size_t>(e.index)].quarantine_reason.data();
        }
        spdlog::error("behaviour '{}' quarantined: {}", behaviour_name(e.index), reason);
        break;
      }
      case core::EventKind::stale_sensors:
        spdlog::warn("no fresh sensor frame: the robot is stopped");
        break;
      case core::EventKind::sensors_fresh:
        spdlog::info("sensor frames are fresh again");
        break;
      case core::EventKind::safety_hold:
        spdlog::warn("a wheel is dropped: holding in Passive until it is down");
        break;
    }
  }
}

void EventLog::link(LinkState state, const std::string& why) {
  const bool up = state == LinkState::streaming;
  if (up != link_up_) {
    api_.broadcast({{"class", "EVENT"}, {"event", up ? "link_up" : "link_down"}, {"message", why}});
  }
  link_up_ = up;
  switch (state) {
    case LinkState::streaming:
      last_link_error_.clear();
      spdlog::info("link up: {}", why);
      break;
    case LinkState::stalled:
      spdlog::warn("stream stalled: {}; requesting it again", why);
      break;
    case LinkState::closed:
      // Each retry fails the same way while the robot is away: say it once.
      if (why != last_link_error_) spdlog::error("link down: {}; reopening with backoff", why);
      last_link_error_ = why;
      break;
    case LinkState::opening:
      spdlog::debug("{}", why);
      break;
  }
  notifier_.status(std::string("link ") + (up ? "up" : "down") + ": " + why);
}

}  // namespace behave::io
