#include "behave/core/controller.hpp"

namespace behave::core {

Controller::Controller(ControllerConfig config, std::vector<GuardedBehaviour> behaviours,
                       NowFn clock)
    : config_(config),
      behaviours_(std::move(behaviours)),
      clock_(clock),
      modes_(config.modes, config.start_mode),
      rng_(config.seed),
      quarantine_reported_(behaviours_.size(), false) {}

std::vector<GuardedBehaviour> Controller::replace_behaviours(std::vector<GuardedBehaviour> next) {
  const bool running = running_;
  set_running(false);
  std::swap(behaviours_, next);
  quarantine_reported_.assign(behaviours_.size(), false);
  set_running(running);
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

ModeRequest Controller::take(std::span<const ControlRequest> requests) {
  ModeRequest mode = ModeRequest::none;
  for (const auto& r : requests) {
    switch (r.kind) {
      case ControlRequest::Kind::mode:
        mode = r.mode;
        break;
      case ControlRequest::Kind::enable:
      case ControlRequest::Kind::disable:
        if (r.behaviour >= 0 && static_cast<std::size_t>(r.behaviour) < behaviours_.size()) {
          auto& b = behaviours_[static_cast<std::size_t>(r.behaviour)];
          b.set_enabled(r.kind == ControlRequest::Kind::enable);
          if (!running_) b.deactivate();
        }
        break;
      case ControlRequest::Kind::drive:
        manual_drive_ = r.drive;
        manual_until_ = r.drive_until;
        break;
    }
  }
  return mode;
}

ControlOutput Controller::step(const SensorFrame& frame, TimePoint now,
                               std::span<const ControlRequest> requests) {
  ControlOutput out;
  const auto period = ticked_ ? now - last_tick_ : std::chrono::nanoseconds(0);
  last_tick_ = now;
  ticked_ = true;
  // A frame that carried no packets is no frame at all (nothing received yet).
  out.fresh = frame.present.bits != 0 && now - frame.stamp <= config_.stale_after;
  if (out.fresh != was_fresh_) {
    out.events.push({out.fresh ? EventKind::sensors_fresh : EventKind::stale_sensors});
  }
  was_fresh_ = out.fresh;
  out.frame_stamp = frame.stamp;

  const ModeRequest request = take(requests);
  const ModeDecision decision = modes_.update(frame, out.fresh, request, now, out.events);
  out.mode = decision.mode;
  out.oi_command = decision.oi_command;
  set_running(decision.behaviours_run);

  DriveCommand drive = DriveCommand::stop();
  out.action = "stop";
  if (decision.behaviours_run && out.fresh) {
    const bool manual = decision.mode == DaemonMode::manual;
    const auto arbitration =
        arbitrate(behaviours_, frame, now, period, rng_, clock_,
                  [&](std::size_t i) { return !manual || behaviours_[i].preempts_manual(); });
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
  report_quarantines(out.events);
  // Safety: nothing moves unless the mode allows it; every wheel within the limit.
  out.send_drive = decision.may_drive;
  out.drive =
      decision.may_drive ? drive.clamped(config_.max_wheel_speed_mm_s) : DriveCommand::stop();
  return out;
}

}  // namespace behave::core
