#include "behave/core/mode_manager.hpp"

namespace behave::core {
namespace {

bool drives(OiMode mode) {
  return mode == OiMode::safe || mode == OiMode::full;
}

}  // namespace

bool on_dock_contacts(const SensorFrame& f) {
  return f.charging_sources.any() || f.is_charging();
}

ModeManager::ModeManager(ModePolicy policy, DaemonMode start_mode)
    : policy_(policy), mode_(start_mode) {}

void ModeManager::change(DaemonMode mode, EventList& events) {
  if (mode == mode_) return;
  mode_ = mode;
  events.push({EventKind::mode_changed});
}

Refusal ModeManager::request(ModeRequest request, bool contacts, TimePoint now, EventList& events) {
  if (request == ModeRequest::none) return Refusal::none;
  if (mode_ == DaemonMode::docked || contacts) {
    if (request != ModeRequest::undock) return Refusal::docked_only_undock;
    undock_started_ = now;
    change(DaemonMode::undocking, events);
    return Refusal::none;
  }
  switch (request) {
    case ModeRequest::idle:
      change(DaemonMode::idle, events);
      break;
    case ModeRequest::automatic:
    case ModeRequest::dock:
      change(DaemonMode::automatic, events);
      break;
    case ModeRequest::manual:
      change(DaemonMode::manual, events);
      break;
    case ModeRequest::undock:
      return Refusal::not_docked;
    case ModeRequest::none:
      break;
  }
  return Refusal::none;
}

OiCommand ModeManager::steer(OiMode reported, OiMode wanted, TimePoint now) {
  if (reported == wanted) return OiCommand::none;
  if (sent_once_ && now - last_oi_command_ < policy_.oi_retry) return OiCommand::none;
  sent_once_ = true;
  last_oi_command_ = now;
  // Off listens only for Start; Passive is what Start gives.
  if (reported == OiMode::off || wanted == OiMode::passive) return OiCommand::start;
  return wanted == OiMode::full ? OiCommand::full : OiCommand::safe;
}

ModeDecision ModeManager::update(const SensorFrame& frame, bool fresh, TimePoint now,
                                 EventList& events) {
  const bool contacts = fresh && on_dock_contacts(frame);
  ModeDecision d;
  if (!fresh) {
    d.mode = mode_;
    return d;  // nothing is driven or commanded on stale sensors
  }
  if (mode_ == DaemonMode::undocking) {
    if (now - undock_started_ >= policy_.undock_time && !contacts) {
      events.push({EventKind::undocked});
      change(policy_.after_undock, events);
    } else {
      d.mode = mode_;
      d.oi_command = steer(frame.oi_mode, policy_.drive_mode, now);
      d.may_drive = frame.oi_mode == policy_.drive_mode;
      d.undock_drive = true;
      d.undock = DriveCommand::straight(-policy_.undock_speed_mm_s);
      return d;
    }
  }
  if (contacts) {
    if (mode_ != DaemonMode::docked) events.push({EventKind::docked});
    change(DaemonMode::docked, events);
    d.mode = mode_;
    // Stop at once (no drive is sent) and make sure the robot is Passive, so it charges.
    d.oi_command =
        drives(frame.oi_mode) ? steer(frame.oi_mode, OiMode::passive, now) : OiCommand::none;
    return d;
  }
  if (mode_ == DaemonMode::docked) {
    events.push({EventKind::contact_lost});
    change(DaemonMode::automatic, events);  // resume docking rather than roll off
  }
  return drive_modes(frame, now, events);
}

ModeDecision ModeManager::drive_modes(const SensorFrame& frame, TimePoint now, EventList& events) {
  ModeDecision d;
  d.mode = mode_;
  if (mode_ == DaemonMode::idle) {
    d.oi_command =
        drives(frame.oi_mode) ? steer(frame.oi_mode, OiMode::passive, now) : OiCommand::none;
    return d;
  }
  d.behaviours_run = true;
  if (frame.oi_mode == policy_.drive_mode) {
    holding_ = false;
    d.may_drive = true;
    return d;
  }
  // Safe fell back to Passive: wait for dropped wheels to come down; after a cliff, re-enter
  // at once so obstacle avoidance can back away.
  if (frame.any_wheel_drop() && frame.oi_mode != OiMode::off) {
    if (!holding_) events.push({EventKind::safety_hold});
    holding_ = true;
    return d;
  }
  holding_ = false;
  d.oi_command = steer(frame.oi_mode, policy_.drive_mode, now);
  return d;
}

}  // namespace behave::core
