// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/runner.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>

#include "behave/alloc/held_bytes.hpp"
#include "behave/core/behaviour_set.hpp"
#include "behave/core/decision_text.hpp"
#include "behave/oi/recording.hpp"
#include "behave/oi/sensor_stream.hpp"
#include "behave/sim/svg.hpp"

namespace behave::sim {
namespace {

// The simulated clock the controller and the guard read; one trial at a time per thread.
thread_local std::chrono::nanoseconds sim_clock{0};
std::chrono::nanoseconds sim_now() {
  return sim_clock;
}

// The lockstep clock reads as a daemon's CLOCK_MONOTONIC does on a board up for a day, not
// from 0: a behaviour's TimePoint{} ("never") is then long ago here as it is on the robot,
// so a trial decides as behaved would on the same frames (the replay round trip checks it).
constexpr std::chrono::nanoseconds runner_epoch = std::chrono::hours(24);

double seconds(SimDuration d) {
  return std::chrono::duration<double>(d).count();
}

// Gap between the bumper and the nearest wall or obstacle on the follower's side, when that
// is a straight stretch of wall (at least `corner_clear_mm` from either end; corners are
// scored by the dwell and bump counts instead); infinity otherwise.
// Farther than this from any solid on its side, the wall follower holds no wall.
constexpr double wall_near_mm = 300.0;

// The nearest solid on the followed side (within ±60° of it), less the robot's radius, and
// whether that nearest point is within `corner_clear_mm` of a segment's end.
struct SideGap {
  double mm = std::numeric_limits<double>::infinity();
  bool near_corner = false;
};

SideGap side_gap(const Simulation& sim, bool right_side, double corner_clear_mm) {
  const auto& body = sim.body();
  const Pose& pose = body.pose();
  const Vec2 side = pose.to_world(Vec2(0, right_side ? -1 : 1)) - pose.position_mm;
  SideGap gap;
  for (const auto& s : body.solid_segments()) {
    const Vec2 at = closest_point(s, pose.position_mm);
    const Vec2 towards = at - pose.position_mm;
    if (towards.dot(side) <= 0.5 * towards.norm()) continue;  // not on that side (within ±60°)
    if (towards.norm() - robot_radius_mm >= gap.mm) continue;
    gap.mm = towards.norm() - robot_radius_mm;
    gap.near_corner = (at - s.a).norm() < corner_clear_mm || (at - s.b).norm() < corner_clear_mm;
  }
  return gap;
}

// Tracks the longest time the robot stayed within `radius` of one spot.
class DwellMeter {
 public:
  void add(SimDuration at, const Vec2& p) {
    if ((p - anchor_).norm() > 250.0 || !started_) {
      anchor_ = p;
      since_ = at;
      started_ = true;
    }
    longest_ = std::max(longest_, seconds(at - since_));
  }
  double longest_s() const { return longest_; }

 private:
  Vec2 anchor_ = Vec2::Zero();
  SimDuration since_{};
  bool started_ = false;
  double longest_ = 0.0;
};

void write_trace(std::ostream& out, const Simulation& sim, const std::string& who,
                 std::string_view action, const SensorFrame& f) {
  const Pose& pose = sim.body().pose();
  out << seconds(sim.now()) << ' ' << pose.position_mm.x() << ' ' << pose.position_mm.y() << ' '
      << pose.heading_rad * 180.0 / std::numbers::pi << ' ' << who << ' ' << action
      << " omni=" << int(f.ir_omni.code) << " left=" << int(f.ir_left.code)
      << " right=" << int(f.ir_right.code) << " bump=" << f.any_bump() << " cliff=" << f.any_cliff()
      << " drop=" << f.any_wheel_drop() << " wheels=" << sim.oi().wheels().left_mm_s << ','
      << sim.oi().wheels().right_mm_s << " oi=" << name(sim.oi().mode()) << '\n';
}

// The trial as behaved records a run: what crossed the simulated cable and each decision.
class TrialRecorder {
 public:
  TrialRecorder(std::vector<std::uint8_t>* out, const RunSetup& setup, const TrialOptions& o,
                const std::vector<std::string>& names)
      : out_(out) {
    if (!out_) return;
    oi::append_recording_header(*out_);
    const nlohmann::json meta{{"source", "behave-sim run"},
                              {"world", setup.world.name},
                              {"seed", o.seed},
                              {"start_mode", "auto"},
                              {"stream_packets", setup.config.stream_packets},
                              {"stream_copies", setup.config.stream_copies},
                              {"period_ms", setup.config.period_ms},
                              {"oi_mode", setup.config.oi_mode},
                              {"behaviours", names}};
    oi::append_record(*out_, oi::RecordKind::meta, {}, meta.dump());
  }
  void from_robot(std::span<const std::uint8_t> bytes, SimDuration at) {
    if (out_ && !bytes.empty()) oi::append_record(*out_, oi::RecordKind::from_robot, at, bytes);
  }
  void to_robot(std::span<const std::uint8_t> command, SimDuration at) {
    if (out_) oi::append_record(*out_, oi::RecordKind::to_robot, at, command);
  }
  void decision(const core::ControlOutput& out, const std::vector<std::string>& names,
                SimDuration at) {
    if (out_)
      oi::append_record(*out_, oi::RecordKind::decision, at, core::decision_text(out, names));
  }

 private:
  std::vector<std::uint8_t>* out_;
};

}  // namespace

Result<TrialResult> run_trial(const RunSetup& setup, const TrialOptions& options) {
  auto behaviours = core::build_behaviours(setup.config, setup.plugin_dir, false);
  if (!behaviours) return Error{behaviours.error()};
  std::vector<std::string> names;
  for (const auto& b : setup.config.behaviours)
    names.push_back(b.name);
  sim_clock = std::chrono::nanoseconds(0);
  // A trial measures the behaviours: they run from the first tick, whatever the config's
  // start_mode says (the shipped one is idle).
  auto controller_settings = core::controller_config(setup.config, options.seed);
  controller_settings.start_mode = core::DaemonMode::automatic;
  core::Controller controller(controller_settings, std::move(*behaviours), sim_now);
  // The daemon's memory budgets hold here too (allocation counts do not depend on the
  // machine, unlike step times).
  controller.meter_held_bytes(alloc::thread_held_bytes);
  Simulation sim(setup.world, {options.seed, options.start_index, {}, setup.keep_svg});
  const auto request = oi::stream_request(setup.config.stream_packets, setup.config.stream_copies);
  oi::SensorStream stream(request);
  TrialRecorder recorder(options.recording, setup, options, names);
  // What the serial link sends on open for a daemon that drives (the runner runs in auto).
  for (const auto& command :
       {oi::encode_start(), setup.config.oi_mode == "full" ? oi::encode_full() : oi::encode_safe(),
        oi::encode_stream(request)}) {
    recorder.to_robot(command, runner_epoch + sim.now());
    sim.receive(command);
  }

  TrialResult r;
  r.seed = options.seed;
  std::map<std::string, double> in_control;
  bool right_side = true;  // the wall follower's side, for the wall-distance error
  for (const auto& b : setup.config.behaviours) {
    if (b.name == setup.wall_follower) {
      Params copy = b.params;  // reading marks a key as read; leave the config's own alone
      right_side = copy.text("side", "right") != "left";
    }
  }
  double wall_error_sq = 0.0;
  DwellMeter dwell;
  SensorFrame frame;
  bool charged_once = false;
  std::size_t events_seen = 0;
  const auto period = std::chrono::duration_cast<SimDuration>(
      std::chrono::duration<double, std::milli>(setup.config.period_ms));
  const auto limit =
      std::chrono::duration_cast<SimDuration>(std::chrono::duration<double>(options.time_limit_s));
  Vec2 last_position = sim.body().pose().position_mm;
  SimDuration at_edge_since{};
  bool at_edge = false;
  while (sim.now() < limit || (r.docked && options.stop_when_docked)) {
    sim.step(period);
    const auto bytes = sim.take_output();
    const auto now = runner_epoch + sim.now();
    recorder.from_robot(bytes, now);
    const auto fed = stream.feed(bytes, TimePoint(now),
                                 [&frame](const SensorFrame& decoded) { frame = decoded; });
    if (fed.hazard_claims > 0) {
      const auto stop = oi::drive_direct_command(DriveCommand::stop());
      recorder.to_robot(stop.view(), now);
      sim.receive(stop.view());
    }
    sim_clock = now;
    // The tick's whole effect, sent as the daemon sends it.
    const auto out = controller.step(frame, TimePoint(now));
    for (const auto& command : out.commands) {
      recorder.to_robot(command.view(), now);
      sim.receive(command.view());
    }
    recorder.decision(out, names, now);
    const std::string who = out.winner >= 0 ? names[static_cast<std::size_t>(out.winner)]
                                            : std::string(out.action.view());
    in_control[who] += seconds(period);
    if (options.trace) write_trace(*options.trace, sim, who, out.action.view(), frame);
    sim.set_label(who);
    for (const auto& e : out.events)
      r.quarantines += e.kind == core::EventKind::quarantined;
    if (who == setup.wall_follower) {
      // The error counts along straight walls; time with no wall near that side at all
      // (lost, or seeking one) counts as away, so a follower that never holds a wall shows.
      const auto gap = side_gap(sim, right_side, setup.wall_corner_clear_mm);
      r.wall_follow_s += seconds(period);
      if (gap.mm >= wall_near_mm) r.wall_away_s += seconds(period);
      if (gap.mm < wall_near_mm && !gap.near_corner) {
        wall_error_sq += (gap.mm - setup.wall_target_gap_mm) * (gap.mm - setup.wall_target_gap_mm);
        ++r.wall_samples;
      }
    }
    const Vec2 position = sim.body().pose().position_mm;
    r.distance_mm += (position - last_position).norm();
    last_position = position;
    dwell.add(sim.now(), position);
    // Held at an edge: a cliff sensor over the drop, frame after frame.
    if (frame.any_cliff() && !at_edge) at_edge_since = sim.now();
    at_edge = frame.any_cliff();
    if (at_edge) r.max_at_edge_s = std::max(r.max_at_edge_s, seconds(sim.now() - at_edge_since));
    const auto& events = sim.events();
    for (; events_seen < events.size(); ++events_seen) {
      const auto kind = events[events_seen].kind;
      r.bumps += kind == EventKind::bump;
      r.cliff_events += kind == EventKind::cliff;
      r.fell |= kind == EventKind::fell;
      if (kind == EventKind::charging && !charged_once) {
        charged_once = true;
        r.docked = true;
        r.time_to_dock_s = seconds(events[events_seen].at);
      }
      if (kind == EventKind::dock_left && charged_once) {
        r.left_dock_after_contact = true;
        const bool wheels_still =
            sim.oi().wheels().left_mm_s == 0 && sim.oi().wheels().right_mm_s == 0;
        ++(wheels_still ? r.roll_offs : r.drive_offs);
      }
      r.charging_losses += kind == EventKind::charging_stopped && charged_once;
    }
    // Docked is not done: the trial goes on for the hold, so that rolling or driving off the
    // dock afterwards (the original program's failure) is seen.
    if (r.docked && options.stop_when_docked &&
        seconds(sim.now()) >= r.time_to_dock_s + options.hold_after_charge_s)
      break;
    if (r.fell) break;
  }
  r.charging_at_end = r.docked && sim.charging();
  r.simulated_s = seconds(sim.now());
  r.wall_error_rms_mm = r.wall_samples
                            ? std::sqrt(wall_error_sq / static_cast<double>(r.wall_samples))
                            : std::numeric_limits<double>::quiet_NaN();
  r.max_dwell_s = dwell.longest_s();
  for (const auto& [name, s] : in_control)
    r.seconds_in_control.emplace_back(name, s);
  if (setup.keep_svg) r.svg = render_svg(sim.world(), sim.trace(), sim.labels(), sim.events());
  return r;
}

Summary summarise(const std::vector<TrialResult>& results, bool success_is_docking) {
  Summary s;
  s.trials = static_cast<int>(results.size());
  std::vector<double> times;
  double bumps = 0, metres = 0, wall_sq = 0;
  for (const auto& r : results) {
    const bool ok =
        success_is_docking ? r.docked && !r.left_dock_after_contact && r.charging_at_end : !r.fell;
    s.successes += ok;
    if (r.docked) times.push_back(r.time_to_dock_s);
    s.left_dock_after_contact += r.left_dock_after_contact;
    s.roll_offs += r.roll_offs;
    s.drive_offs += r.drive_offs;
    s.charging_losses += r.charging_losses;
    bumps += r.bumps;
    metres += r.distance_mm / 1000.0;
    s.max_dwell_s = std::max(s.max_dwell_s, r.max_dwell_s);
    s.max_at_edge_s = std::max(s.max_at_edge_s, r.max_at_edge_s);
    s.falls += r.fell;
    s.quarantines += r.quarantines;
    if (r.wall_samples)
      wall_sq += r.wall_error_rms_mm * r.wall_error_rms_mm * static_cast<double>(r.wall_samples);
    s.wall_samples += r.wall_samples;
    s.wall_follow_s += r.wall_follow_s;
    s.wall_away_s += r.wall_away_s;
  }
  if (s.trials == 0) return s;
  const double n = s.trials, p = s.successes / n, z = 1.96;
  s.success_rate = p;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  s.ci_low = std::max(0.0, centre - half);
  s.ci_high = std::min(1.0, centre + half);
  s.any_docked = !times.empty();
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    s.median_time_to_dock_s = times[times.size() / 2];
  }
  s.mean_bumps = bumps / n;
  s.bumps_per_m = metres > 0 ? bumps / metres : 0.0;
  s.distance_m = metres;
  // No sample is no evidence: nan, which every threshold refuses, not a perfect 0.
  s.wall_error_rms_mm = s.wall_samples ? std::sqrt(wall_sq / static_cast<double>(s.wall_samples))
                                       : std::numeric_limits<double>::quiet_NaN();
  s.wall_away_fraction = s.wall_follow_s > 0 ? s.wall_away_s / s.wall_follow_s
                                             : std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace behave::sim
