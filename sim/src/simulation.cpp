// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/simulation.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

#include "behave/oi/packets.hpp"
#include "behave/oi/sensor_encode.hpp"

namespace behave::sim {
namespace {

constexpr SimDuration trace_period = std::chrono::milliseconds(20);

std::int16_t saturate_i16(double value) {
  return static_cast<std::int16_t>(std::clamp(std::lround(value), -32768L, 32767L));
}

std::uint16_t wrap_u16(double counts) {
  return static_cast<std::uint16_t>(static_cast<std::int64_t>(std::floor(counts)) & 0xFFFF);
}

double seconds(SimDuration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

std::string_view name(EventKind kind) {
  switch (kind) {
    case EventKind::bump:
      return "bump";
    case EventKind::cliff:
      return "cliff";
    case EventKind::fell:
      return "fell";
    case EventKind::wheel_drop:
      return "wheel_drop";
    case EventKind::dock_contact:
      return "dock_contact";
    case EventKind::dock_left:
      return "dock_left";
    case EventKind::charging:
      return "charging";
    case EventKind::charging_stopped:
      return "charging_stopped";
    case EventKind::safety_trip:
      return "safety_trip";
    case EventKind::reset:
      return "reset";
    case EventKind::unknown_opcode:
      return "unknown_opcode";
  }
  return "?";
}

std::string_view reset_banner() {
  return "bl-start\r\nSTR730\r\nbootloader id: #x47186549 82ECCFFF\r\n"
         "bootloader info rev: #xF000\r\nbootloader rev: #x0001\r\n2007-05-14-1715-L   \r\n"
         "Roomba by iRobot!\r\nstr730\r\n2012-03-22-1133-L   \r\nbattery-current-zero 252\r\n"
         "\r\n2015-08-20-1506-L   \r\nr3_robot/tags/release-3.4.1:6040 CLEAN\r\n\r\n"
         "bootloader id: 4718 6549 82EC CFFF\r\nassembly: 3.3\r\nrevision: 0\r\n"
         "flash version: 11\r\nflash info crc passed: 1\r\n\r\nprocessor-sleep\r\n";
}

namespace {

// Whether the robot's body fits at p: clear of every solid edge and not over a drop.
bool fits(const World& world, const std::vector<Segment>& solid, const Vec2& p) {
  for (const auto& s : solid) {
    if ((closest_point(s, p) - p).norm() < robot_radius_mm + 5.0) return false;
  }
  return std::none_of(world.cliffs.begin(), world.cliffs.end(),
                      [&](const Polygon& c) { return inside_polygon(c.points, p); });
}

Pose spread_start(const World& world, int start_index, std::mt19937_64& rng) {
  std::size_t index = 0;
  if (start_index >= 0) {
    index = static_cast<std::size_t>(start_index) % world.starts.size();
  } else {
    index = std::uniform_int_distribution<std::size_t>(0, world.starts.size() - 1)(rng);
  }
  const StartPose& start = world.starts[index];
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Pose pose = start.pose;
  pose.position_mm += Vec2(unit(rng), unit(rng)) * start.spread_mm;
  pose.heading_rad =
      wrap_angle(pose.heading_rad + degrees_to_radians(start.spread_deg) * unit(rng));
  return pose;
}

}  // namespace

Pose pick_start(const World& world, int start_index, std::mt19937_64& rng) {
  const auto solid = solid_segments(world);
  Pose pose = spread_start(world, start_index, rng);
  // A spread start that lands in furniture is drawn again (boundedly; the pose itself is
  // taken as the world's author wrote it).
  for (int attempt = 0; attempt < 100 && !fits(world, solid, pose.position_mm); ++attempt) {
    pose = spread_start(world, start_index, rng);
  }
  return pose;
}

Simulation::Simulation(World world, SimOptions options)
    : world_(std::move(world)),
      options_(options),
      rng_(options.seed),
      body_(world_, pick_start(world_, options.start_index, rng_)),
      optics_(dock_optics(world_)),
      seat_(dock_seat(world_.dock)),
      charge_mah_(world_.battery.charge_mah),
      current_ma_(world_.battery.idle_current_ma) {
  sample_sensors();
  trace_.push_back({now_, body_.pose(), label_});
}

void Simulation::set_label(const std::string& label) {
  const auto found = std::find(labels_.begin(), labels_.end(), label);
  if (found != labels_.end()) {
    label_ = static_cast<int>(found - labels_.begin());
  } else {
    labels_.push_back(label);
    label_ = static_cast<int>(labels_.size() - 1);
  }
}

void Simulation::lift(bool lifted) {
  body_.set_lifted(lifted);
}

void Simulation::record(EventKind kind) {
  events_.push_back({now_, kind, body_.pose().position_mm});
}

std::optional<SimDuration> Simulation::next_frame_at() const {
  if (!oi_.streaming()) return std::nullopt;
  return next_frame_;
}

void Simulation::receive(std::span<const std::uint8_t> bytes) {
  if (now_ < booting_until_) {  // not listening yet
    counters_.bytes_ignored_booting += bytes.size();
    return;
  }
  bool was_reset = false;
  for (const auto& command : reader_.feed(bytes)) {
    if (was_reset) break;  // what followed Reset in the same write reached a booting robot
    const bool was_streaming = oi_.streaming();
    const OiEffect effect = oi_.apply(command);
    if (observer_) observer_(now_, command, oi_.mode());
    if (!command.known) {
      ++counters_.unknown_opcodes;
      record(EventKind::unknown_opcode);
      continue;
    }
    ++counters_.commands;
    switch (effect) {
      case OiEffect::reset:
        reset_robot();
        was_reset = true;
        break;
      case OiEffect::query: {
        const SensorFrame sensed = sense();
        const auto reply = oi::encode_query_reply(oi_.query_ids(), sensed);
        if (reply_sink_) reply_sink_(oi::encode_stream_frame(oi_.query_ids(), sensed));
        send(reply);
        take_odometry_if_reported(oi_.query_ids());
        break;
      }
      case OiEffect::stream_started:
      case OiEffect::stream_resumed:
        if (!was_streaming || effect == OiEffect::stream_started)
          next_frame_ = now_ + stream_period;
        break;
      default:
        break;
    }
  }
  if (was_reset) reader_ = oi::CommandReader{};  // a half-read command is lost too
}

void Simulation::reset_robot() {
  record(EventKind::reset);
  const auto banner = reset_banner();
  std::vector<std::string_view> lines;
  for (std::size_t from = 0; from < banner.size();) {
    const auto end = banner.find('\n', from);
    const auto next = end == std::string_view::npos ? banner.size() : end + 1;
    lines.push_back(banner.substr(from, next - from));
    from = next;
  }
  const auto boot =
      std::chrono::duration_cast<SimDuration>(std::chrono::duration<double>(world_.reset_boot_s));
  banner_due_.clear();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto at = lines.size() > 1
                        ? boot * static_cast<long>(i) / static_cast<long>(lines.size() - 1)
                        : SimDuration{};
    banner_due_.emplace_back(now_ + at, lines[i]);
  }
  booting_until_ = now_ + boot;
  emit_due_banner();
}

void Simulation::emit_due_banner() {
  std::size_t sent = 0;
  for (; sent < banner_due_.size() && banner_due_[sent].first <= now_; ++sent) {
    const auto line = banner_due_[sent].second;
    send(std::span(reinterpret_cast<const std::uint8_t*>(line.data()), line.size()));
  }
  banner_due_.erase(banner_due_.begin(), banner_due_.begin() + static_cast<long>(sent));
}

void Simulation::step(SimDuration dt) {
  const SimDuration until = now_ + dt;
  while (now_ + physics_step <= until) {
    now_ += physics_step;
    physics_tick();
    if (!banner_due_.empty()) emit_due_banner();
    if (oi_.streaming() && now_ >= next_frame_) {
      emit_faults();
      emit_frame();
      next_frame_ += stream_period;
    }
  }
}

oi::Bytes Simulation::take_output() {
  return std::exchange(output_, {});
}

void Simulation::send(std::span<const std::uint8_t> bytes) {
  const auto& f = options_.faults;
  const double drop = f.drop_byte_probability, insert = f.insert_byte_probability,
               substitute = f.substitute_byte_probability;
  if (drop <= 0 && insert <= 0 && substitute <= 0) {  // a clean cable: the bytes as they are
    output_.insert(output_.end(), bytes.begin(), bytes.end());
    counters_.bytes_sent += bytes.size();
    return;
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> any_byte(0, 255);
  for (auto b : bytes) {
    if (drop > 0 && unit(rng_) < drop) continue;
    if (substitute > 0 && unit(rng_) < substitute) b = static_cast<std::uint8_t>(any_byte(rng_));
    output_.push_back(b);
    ++counters_.bytes_sent;
    if (insert > 0 && unit(rng_) < insert) {
      output_.push_back(static_cast<std::uint8_t>(any_byte(rng_)));
      ++counters_.bytes_sent;
    }
  }
}

namespace {

// The same pose to the bit: then every ray and beam meets what it met before.
bool same_pose(const Pose& a, const Pose& b) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  return bits(a.position_mm.x()) == bits(b.position_mm.x()) &&
         bits(a.position_mm.y()) == bits(b.position_mm.y()) &&
         bits(a.heading_rad) == bits(b.heading_rad);
}

}  // namespace

void Simulation::sample_sensors() {
  const Pose& pose = body_.pose();
  if (!sampled_ || !same_pose(sampled_->pose, pose))
    sampled_ = {pose, light_bump_hits(world_, body_), ir_beams_at(world_, pose, optics_)};
  light_bumps_ = light_bumps_from(world_, sampled_->light_bumps, rng_);
  ir_ = receive_ir(world_, sampled_->ir, rng_);
}

void Simulation::emit_faults() {
  const auto& f = options_.faults;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double period_s = seconds(stream_period);
  if (f.garbage_bursts_per_s > 0 && unit(rng_) < f.garbage_bursts_per_s * period_s) {
    std::uniform_int_distribution<int> any_byte(0, 255);
    oi::Bytes garbage;
    for (int i = 0; i < f.garbage_burst_bytes; ++i)
      garbage.push_back(static_cast<std::uint8_t>(any_byte(rng_)));
    send(garbage);
  }
  if (f.chatter_lines_per_s > 0 && unit(rng_) < f.chatter_lines_per_s * period_s) {
    static constexpr std::string_view chatter =
        "bat:   min 0  sec 12  mV 16812  mA 1183  tenths-deg-C 241  mAH 1735  state 2  \r\n";
    send(std::span(reinterpret_cast<const std::uint8_t*>(chatter.data()), chatter.size()));
  }
}

void Simulation::emit_frame() {
  sample_sensors();
  const auto& f = options_.faults;
  const double t = seconds(now_);
  if (f.stall_at_s >= 0 && t >= f.stall_at_s && t < f.stall_at_s + f.stall_for_s) return;
  auto frame = oi::encode_stream_frame(oi_.stream_ids(), sense());
  if (f.resample_copies) resample_second_copies(frame);
  if (frame_sink_) frame_sink_(frame);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Past the 15 ms slot the real stream corrupts; here it shows as a bad checksum.
  const bool overloaded = frame.size() > oi::stream_slot_bytes;
  if (overloaded ||
      (f.corrupt_checksum_probability > 0 && unit(rng_) < f.corrupt_checksum_probability)) {
    frame.back() ^= 0x55;
  }
  send(frame);
  ++counters_.frames_sent;
  take_odometry_if_reported(oi_.stream_ids());
}

// The second copy of each packet from a later sample: the light bumps read again (with
// their noise) and, while the wheels turn, the encoders a count on.
void Simulation::resample_second_copies(oi::Bytes& frame) {
  const auto ids = oi_.stream_ids();
  sample_sensors();
  SensorFrame later = sense();
  if (oi_.wheels().left_mm_s != 0) ++later.left_encoder_counts;
  if (oi_.wheels().right_mm_s != 0) ++later.right_encoder_counts;
  const auto again = oi::encode_stream_frame(ids, later);
  std::size_t offset = 2;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::size_t size = 1 + oi::data_size(ids[i]).value_or(0);
    if (std::find(ids.begin(), ids.begin() + static_cast<long>(i), ids[i]) !=
        ids.begin() + static_cast<long>(i))
      std::copy_n(again.begin() + static_cast<long>(offset), size,
                  frame.begin() + static_cast<long>(offset));
    offset += size;
  }
  frame.back() = oi::stream_checksum(std::span(frame).first(frame.size() - 1));
}

// Distance and angle count from their last report; what the report rounded off is kept.
void Simulation::take_odometry_if_reported(std::span<const std::uint8_t> ids) {
  // Asked every frame with the same list: worked out once per list.
  if (!std::equal(ids.begin(), ids.end(), odometry_ids_.begin(), odometry_ids_.end())) {
    odometry_ids_.assign(ids.begin(), ids.end());
    odometry_reported_ = odometry_packets_in(ids);
  }
  if (odometry_reported_.distance) distance_mm_ -= saturate_i16(distance_mm_);
  if (odometry_reported_.angle) angle_deg_ -= saturate_i16(angle_deg_);
}

Simulation::OdometryReported Simulation::odometry_packets_in(std::span<const std::uint8_t> ids) {
  const auto covers = [&](std::uint8_t packet) {
    return std::any_of(ids.begin(), ids.end(), [&](std::uint8_t id) {
      const auto group = oi::group_info(id);
      return id == packet || (group && group->first <= packet && packet <= group->last);
    });
  };
  return {covers(19), covers(20)};
}

void Simulation::physics_tick() {
  const double dt_s = seconds(physics_step);
  body_.set_wheel_targets(oi_.wheels().left_mm_s, oi_.wheels().right_mm_s);
  body_.step(dt_s, rng_);
  oi_.advance(dt_s);
  const double left = body_.take_left_travel_mm();
  const double right = body_.take_right_travel_mm();
  // Not quadrature: the firmware counts in the commanded direction (up when commanded 0).
  const auto counted = [](double travel, double commanded) {
    return (commanded < 0 ? -1.0 : 1.0) * std::abs(travel) / create2::mm_per_encoder_count;
  };
  left_encoder_ += counted(left, body_.target_left_mm_s());
  right_encoder_ += counted(right, body_.target_right_mm_s());
  distance_mm_ += (left + right) / 2.0;
  angle_deg_ += radians_to_degrees((right - left) / create2::wheelbase_mm);
  cliffs_ = read_cliffs(world_, body_.pose(), rng_);
  check_hazards();
  update_charging(dt_s);
  if (options_.keep_trace && now_ - trace_.back().at >= trace_period)
    trace_.push_back({now_, body_.pose(), label_});
}

void Simulation::check_hazards() {
  const Bumper bumper = body_.bumper();
  if ((bumper.left && !last_bumper_.left) || (bumper.right && !last_bumper_.right)) {
    record(EventKind::bump);
  }
  last_bumper_ = bumper;
  const bool cliff =
      std::any_of(cliffs_.cliff.begin(), cliffs_.cliff.end(), [](bool c) { return c; });
  if (cliff && !last_cliff_) record(EventKind::cliff);
  last_cliff_ = cliff;
  if (cliff && oi_.cliff_trips_now() && oi_.trip(SafetyTrip::cliff)) record(EventKind::safety_trip);
  const bool drop = wheel_dropped(world_, body_, true) || wheel_dropped(world_, body_, false);
  if (drop && !last_drop_ && !body_.fell()) record(EventKind::wheel_drop);
  if (body_.fell() && !last_fell_) record(EventKind::fell);  // hanging first, or at once
  last_drop_ = drop;
  last_fell_ = body_.fell();
  if (drop && oi_.trip(SafetyTrip::wheel_drop)) record(EventKind::safety_trip);
  const bool contact = read_dock_contact(world_, seat_, body_.pose()).touching;
  if (contact != contact_) {
    record(contact ? EventKind::dock_contact : EventKind::dock_left);
    contact_since_ = now_;
  }
  contact_ = contact;
  if (contact_ && oi_.trip(SafetyTrip::charger)) record(EventKind::safety_trip);
}

void Simulation::update_charging(double dt_s) {
  const auto& b = world_.battery;
  const bool was_charging = charging_;
  // The charger charges only outside Safe/Full, after the robot has noticed the contacts.
  charging_ = contact_ && oi_.mode() == OiMode::passive &&
              seconds(now_ - contact_since_) >= world_.dock.charge_detect_delay_s;
  if (charging_ && !was_charging) record(EventKind::charging);
  // On the contacts still: the charger stopped because the robot left Passive.
  if (!charging_ && was_charging && contact_) record(EventKind::charging_stopped);
  const double speed = (std::abs(body_.left_mm_s()) + std::abs(body_.right_mm_s())) / 2.0;
  current_ma_ =
      charging_ ? b.charging_current_ma : b.idle_current_ma + b.drive_current_ma_per_mm_s * speed;
  charge_mah_ = std::clamp(charge_mah_ + current_ma_ * dt_s / 3600.0, 0.0, b.capacity_mah);
}

SensorFrame Simulation::sense() const {
  SensorFrame f;
  const bool drop_left = wheel_dropped(world_, body_, true);
  const bool drop_right = wheel_dropped(world_, body_, false);
  f.bump_left = body_.bumper().left;
  f.bump_right = body_.bumper().right;
  f.wheel_drop_left = drop_left;
  f.wheel_drop_right = drop_right;
  f.cliff_left = cliffs_.cliff[0];
  f.cliff_front_left = cliffs_.cliff[1];
  f.cliff_front_right = cliffs_.cliff[2];
  f.cliff_right = cliffs_.cliff[3];
  f.cliff_left_signal = cliffs_.signal[0];
  f.cliff_front_left_signal = cliffs_.signal[1];
  f.cliff_front_right_signal = cliffs_.signal[2];
  f.cliff_right_signal = cliffs_.signal[3];
  f.ir_omni = ir_.omni;
  f.ir_left = ir_.left;
  f.ir_right = ir_.right;
  f.distance_mm = saturate_i16(distance_mm_);
  f.angle_deg = saturate_i16(angle_deg_);
  const auto& b = world_.battery;
  if (charging_) {
    f.charging_state =
        charge_mah_ < 0.95 * b.capacity_mah ? ChargingState::full_charging : ChargingState::trickle;
  }
  const double fraction = charge_mah_ / b.capacity_mah;
  f.voltage_mv = static_cast<std::uint16_t>(std::lround(14000 + 2800 * fraction));
  f.current_ma = saturate_i16(current_ma_);
  f.temperature_c = static_cast<std::int8_t>(std::lround(b.temperature_c));
  f.battery_charge_mah = static_cast<std::uint16_t>(std::lround(charge_mah_));
  f.battery_capacity_mah = static_cast<std::uint16_t>(std::lround(b.capacity_mah));
  f.charging_sources.home_base = contact_;
  f.oi_mode = oi_.mode();
  f.song_number = oi_.song_number;
  f.song_playing = oi_.song_playing;
  f.stream_packet_count = static_cast<std::uint8_t>(oi_.stream_ids().size());
  f.requested_velocity_mm_s = oi_.requested_velocity_mm_s;
  f.requested_radius_mm = oi_.requested_radius_mm;
  f.requested_right_velocity_mm_s = oi_.requested_right_velocity_mm_s;
  f.requested_left_velocity_mm_s = oi_.requested_left_velocity_mm_s;
  f.left_encoder_counts = wrap_u16(left_encoder_);
  f.right_encoder_counts = wrap_u16(right_encoder_);
  const auto& lb = light_bumps_;
  f.light_bumper = {lb.detected[0], lb.detected[1], lb.detected[2],
                    lb.detected[3], lb.detected[4], lb.detected[5]};
  f.light_bump_left_signal = lb.signal[0];
  f.light_bump_front_left_signal = lb.signal[1];
  f.light_bump_centre_left_signal = lb.signal[2];
  f.light_bump_centre_right_signal = lb.signal[3];
  f.light_bump_front_right_signal = lb.signal[4];
  f.light_bump_right_signal = lb.signal[5];
  f.wall = lb.detected[5];  // the deprecated wall sensor is the right light bump
  f.wall_signal = static_cast<std::uint16_t>(lb.signal[5] / 4);
  f.left_motor_current_ma = saturate_i16(std::abs(body_.left_mm_s()) * 0.4);
  f.right_motor_current_ma = saturate_i16(std::abs(body_.right_mm_s()) * 0.4);
  f.stasis.forward_progress = body_.left_mm_s() + body_.right_mm_s() > 0 && !body_.blocked() &&
                              std::abs(body_.left_mm_s() - body_.right_mm_s()) < 50;
  return f;
}

}  // namespace behave::sim
