// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/mode_manager.hpp"

namespace behave::core {
namespace {

bool drives(std::optional<OiMode> mode) {
  return mode == OiMode::safe || mode == OiMode::full;
}

}  // namespace

bool on_dock_contacts(const SensorFrame& f) {
  return f.charging_sources.any() || f.is_charging();
}

ModeManager::ModeManager(ModePolicy policy, DaemonMode start_mode)
    : policy_(policy),
      mode_(start_mode),
      contacts_(false, policy.evidence_frames),
      wheel_dropped_(false, policy.evidence_frames),
      oi_mode_(std::nullopt, policy.evidence_frames) {}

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

OiCommand ModeManager::steer(std::optional<OiMode> reported, OiMode wanted, TimePoint now) {
  if (!reported || *reported == wanted) return OiCommand::none;
  if (sent_once_ && now - last_oi_command_ < policy_.oi_retry) return OiCommand::none;
  sent_once_ = true;
  last_oi_command_ = now;
  // Off listens only for Start; Passive is what Start gives.
  if (reported == OiMode::off || wanted == OiMode::passive) return OiCommand::start;
  return wanted == OiMode::full ? OiCommand::full : OiCommand::safe;
}

ModeDecision ModeManager::update(const SensorFrame& frame, bool fresh, TimePoint now,
                                 EventList& events) {
  ModeDecision d;
  d.mode = mode_;
  if (!fresh) return d;  // nothing is driven or commanded on stale sensors
  contacts_.observe(on_dock_contacts(frame));
  wheel_dropped_.observe(frame.any_wheel_drop());
  oi_mode_.observe(frame.oi_mode);
  if (mode_ == DaemonMode::undocking) {
    if (auto undocking = undock(now, events)) return *undocking;
  }
  if (contacts_.agreed()) return on_dock(now, events);
  if (mode_ == DaemonMode::docked) {
    // Lost without an undock request: back to what it was doing, so docking resumes in
    // auto, and an idle robot stays idle: it never starts moving on its own.
    events.push({EventKind::contact_lost});
    change(before_docked_, events);
  }
  d = drive_modes(frame, now, events);
  // Contacts in this frame alone: not yet docked, but stop at once rather than push on.
  if (on_dock_contacts(frame)) d.may_drive = false;
  return d;
}

// Backing off the dock; nullopt once done (the contacts gone for N frames). On powered
// contacts Safe cannot be had: the OI drops Safe back to Passive while the charger is powered
// (create2-oi.md, "Safe mode falls back"). So the robot backs off in Full, whose charger
// safety is off, and goes back to the drive mode once the contacts are gone; behaved's
// safety filter vetoes cliffs and drops throughout, in either mode.
std::optional<ModeDecision> ModeManager::undock(TimePoint now, EventList& events) {
  if (now - undock_started_ >= policy_.undock_time && !contacts_.agreed()) {
    events.push({EventKind::undocked});
    change(policy_.after_undock, events);
    return std::nullopt;
  }
  const OiMode wanted = contacts_.agreed() ? OiMode::full : policy_.drive_mode;
  ModeDecision d;
  d.mode = mode_;
  d.oi_command = steer(oi_mode_.agreed(), wanted, now);
  d.may_drive = oi_mode_.agreed() == wanted;
  d.undock_drive = true;
  d.undock = DriveCommand::straight(-policy_.undock_speed_mm_s);
  return d;
}

// On powered contacts: not driven, and Passive so the robot charges.
ModeDecision ModeManager::on_dock(TimePoint now, EventList& events) {
  if (mode_ != DaemonMode::docked) {
    before_docked_ = mode_;
    events.push({EventKind::docked});
  }
  change(DaemonMode::docked, events);
  ModeDecision d;
  d.mode = mode_;
  const std::optional<OiMode> reported = oi_mode_.agreed();
  d.oi_command = drives(reported) ? steer(reported, OiMode::passive, now) : OiCommand::none;
  return d;
}

ModeDecision ModeManager::drive_modes(const SensorFrame& frame, TimePoint now, EventList& events) {
  ModeDecision d;
  d.mode = mode_;
  const std::optional<OiMode> reported = oi_mode_.agreed();
  if (mode_ == DaemonMode::idle) {
    d.oi_command = drives(reported) ? steer(reported, OiMode::passive, now) : OiCommand::none;
    return d;
  }
  d.behaviours_run = true;
  // Driving needs this frame to show the drive mode too (a frame that says otherwise stops
  // the robot for its tick: stopping never waits). At start, before the mode is known, the
  // first frame that shows it will do: the link asked for it, and a frame that wrongly
  // says so moves nothing, since the OI ignores Drive Direct in Passive.
  const bool shows_drive_mode = frame.oi_mode == policy_.drive_mode;
  if (shows_drive_mode && (reported == policy_.drive_mode || !reported)) {
    holding_ = false;
    d.may_drive = true;
    return d;
  }
  // Safe fell back to Passive: wait for dropped wheels to come down (N frames); after a
  // cliff, re-enter at once so obstacle avoidance can back away.
  if ((frame.any_wheel_drop() || wheel_dropped_.agreed()) && reported && reported != OiMode::off) {
    if (!holding_) events.push({EventKind::safety_hold});
    holding_ = true;
    return d;
  }
  holding_ = false;
  if (reported != policy_.drive_mode) d.oi_command = steer(reported, policy_.drive_mode, now);
  return d;
}

}  // namespace behave::core
