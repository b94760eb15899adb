// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/controller.hpp"

#include <algorithm>
#include <utility>

namespace behave::core {

Controller::Controller(ControllerConfig config, std::vector<GuardedBehaviour> behaviours,
                       NowFn clock, NowFn wall_clock)
    : config_(config),
      behaviours_(std::move(behaviours)),
      clock_(clock),
      wall_clock_(wall_clock),
      modes_(config.modes, config.start_mode),
      safety_(config.safety),
      rng_(config.seed),
      quarantine_reported_(behaviours_.size(), false) {}

std::vector<GuardedBehaviour> Controller::replace_behaviours(std::vector<GuardedBehaviour> next) {
  const bool running = running_;
  set_running(false);
  std::swap(behaviours_, next);
  quarantine_reported_.assign(behaviours_.size(), false);
  set_running(running);
  set_replaced_ = true;
  return next;
}

void Controller::set_running(bool running) {
  if (running == running_) return;
  running_ = running;
  for (auto& b : behaviours_)
    running ? b.activate() : b.deactivate();
}

void Controller::report_quarantines(EventList& events) {
  for (std::size_t i = 0; i < behaviours_.size(); ++i) {
    if (behaviours_[i].quarantined() && !quarantine_reported_[i]) {
      quarantine_reported_[i] = true;
      events.push({EventKind::quarantined, static_cast<int>(i)});
    }
  }
}

// Requests apply in the order they came, so a drive right after "mode manual" is taken.
RequestReply Controller::apply(const ControlRequest& r, bool on_contacts, TimePoint now,
                               EventList& events) {
  RequestReply reply;
  reply.ticket = r.ticket;
  switch (r.kind) {
    case ControlRequest::Kind::mode:
      reply.refusal = modes_.request(r.mode, on_contacts, now, events);
      break;
    case ControlRequest::Kind::enable:
    case ControlRequest::Kind::disable: {
      if (r.behaviour < 0 || static_cast<std::size_t>(r.behaviour) >= behaviours_.size()) {
        reply.refusal = Refusal::no_such_behaviour;
        break;
      }
      auto& b = behaviours_[static_cast<std::size_t>(r.behaviour)];
      b.set_enabled(r.kind == ControlRequest::Kind::enable);
      if (!running_) b.deactivate();
      reply.behaviour = r.behaviour;
      reply.enabled = b.enabled();
      break;
    }
    case ControlRequest::Kind::drive: {
      if (modes_.mode() != DaemonMode::manual) {
        reply.refusal = Refusal::not_manual;
        break;
      }
      // The dead-man: a drive lapses after manual_timeout unless renewed, however long asked.
      const auto lasts = r.drive_for.count() < 0 ? config_.manual_timeout
                                                 : std::min(r.drive_for, config_.manual_timeout);
      manual_drive_ = r.drive;
      manual_until_ = now + lasts;
      break;
    }
    case ControlRequest::Kind::locate:
      locate_asked_ = true;
      break;
  }
  return reply;
}

void Controller::take(std::span<const ControlRequest> requests, bool on_contacts, TimePoint now,
                      ControlOutput& out) {
  const auto taken = std::min(requests.size(), max_requests_per_tick);
  for (std::size_t i = 0; i < taken; ++i)
    out.replies.push(apply(requests[i], on_contacts, now, out.events));
}

DriveCommand Controller::choose_drive(const ModeDecision& decision, const SensorFrame& frame,
                                      TimePoint now, std::chrono::nanoseconds period,
                                      bool same_frame, ControlOutput& out) {
  DriveCommand drive = DriveCommand::stop();
  out.action = "stop";
  if (decision.behaviours_run && out.fresh) {
    const bool manual = decision.mode == DaemonMode::manual;
    const auto arbitration = arbitrate(
        behaviours_, frame, now, period, rng_, clock_,
        [&](std::size_t i) { return !manual || behaviours_[i].preempts_manual(); }, stepping_,
        wall_clock_, held_bytes_, same_frame);
    if (arbitration.winner >= 0) {
      out.winner = arbitration.winner;
      out.action = arbitration.proposal.action;
      drive = arbitration.proposal.drive;
    } else if (manual && now < manual_until_) {
      out.action = "manual";
      drive = manual_drive_;
    }
  }
  if (decision.undock_drive) {
    out.action = "undock";
    drive = decision.undock;
  }
  return drive;
}

namespace {

// The locate chirp: song 3 (the behaviours leave the songs alone), a rising fifth, 0.6 s.
constexpr std::uint8_t locate_song = 3;
constexpr oi::SongNote locate_notes[] = {{79, 16}, {86, 24}};

}  // namespace

// Defined and played at once, in any mode: the robot sings in Passive, Safe and Full alike,
// and a song never moves it.
void Controller::add_locate(ControlOutput& out) {
  if (!std::exchange(locate_asked_, false)) return;
  out.commands.push(oi::song_command(locate_song, locate_notes));
  out.commands.push(oi::play_command(locate_song));
}

void Controller::add_commands(const ModeDecision& decision, ControlOutput& out) {
  switch (decision.oi_command) {
    case OiCommand::start:
      out.commands.push(oi::start_command());
      break;
    case OiCommand::safe:
      out.commands.push(oi::safe_command());
      break;
    case OiCommand::full:
      out.commands.push(oi::full_command());
      break;
    case OiCommand::none:
      break;
  }
  if (out.send_drive) {
    out.commands.push(oi::drive_direct_command(out.drive));
    drove_ = !out.drive.is_stop();
    idle_ticks_ = 0;
    add_locate(out);
    return;
  }
  // Not driving: make sure the wheels are stopped, and say so again now and then in case a
  // byte was lost. The robot is never left driving uncommanded.
  if (drove_ || ++idle_ticks_ % config_.idle_stop_every_ticks == 0)
    out.commands.push(oi::drive_direct_command(DriveCommand::stop()));
  drove_ = false;
  add_locate(out);
}

ControlOutput Controller::step(const SensorFrame& frame, TimePoint now,
                               std::span<const ControlRequest> requests) {
  ControlOutput out;
  // A tick on the frame the last one had (the loop's deadline fallback: the frame is late)
  // does not step the behaviours again, and their period runs from the tick that did.
  const bool same_frame = ticked_ && frame.stamp == last_frame_stamp_;
  const auto period = ticked_ ? now - last_tick_ : std::chrono::nanoseconds(0);
  if (!same_frame) last_tick_ = now;
  last_frame_stamp_ = frame.stamp;
  ticked_ = true;
  // A frame that carried no packets is no frame at all (nothing received yet).
  out.fresh = frame.present.bits != 0 && now - frame.stamp <= config_.stale_after;
  if (out.fresh != was_fresh_) {
    out.events.push({out.fresh ? EventKind::sensors_fresh : EventKind::stale_sensors});
  }
  was_fresh_ = out.fresh;
  out.frame_stamp = frame.stamp;
  out.new_behaviour_set = std::exchange(set_replaced_, false);

  take(requests, out.fresh && on_dock_contacts(frame), now, out);
  ModeDecision decision = modes_.update(frame, out.fresh, now, out.events);
  out.mode = decision.mode;
  set_running(decision.behaviours_run);
  const DriveCommand drive = choose_drive(decision, frame, now, period, same_frame, out);
  report_quarantines(out.events);
  // A step that took long (it slept, or the thread was starved) decided on a frame that may
  // now be stale: such a decision is not fresh, and not driven.
  if (wall_clock_ && out.fresh && TimePoint(wall_clock_()) - frame.stamp > config_.stale_after) {
    out.fresh = false;
    was_fresh_ = false;
    out.events.push({EventKind::stale_sensors});
    decision.may_drive = false;
  }
  // Safety: nothing moves unless the mode allows it; the filter vetoes what the hazards
  // forbid, whoever proposed it; every wheel within the limit.
  Filtered filtered{drive, Veto::none};
  if (out.fresh) filtered = safety_.apply(frame, drive, now);
  out.send_drive = decision.may_drive;
  out.vetoed_by = decision.may_drive ? filtered.veto : Veto::none;
  out.drive = decision.may_drive ? filtered.drive.clamped(config_.max_wheel_speed_mm_s)
                                 : DriveCommand::stop();
  add_commands(decision, out);
  for (auto& reply : out.replies)
    reply.mode = out.mode;
  return out;
}

}  // namespace behave::core
