// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/status_json.hpp"

#include <chrono>
#include <cstdio>

#include "behave/io/log.hpp"

#include "behave/oi/packets.hpp"

namespace behave::io {

using nlohmann::json;

std::string_view name(LinkState state) {
  switch (state) {
    case LinkState::closed:
      return "down";
    case LinkState::opening:
      return "opening";
    case LinkState::streaming:
      return "up";
    case LinkState::stalled:
      return "stalled";
  }
  return "?";
}

namespace {

std::string_view charging_state_name(ChargingState s) {
  switch (s) {
    case ChargingState::not_charging:
      return "not_charging";
    case ChargingState::reconditioning:
      return "reconditioning";
    case ChargingState::full_charging:
      return "full_charging";
    case ChargingState::trickle:
      return "trickle";
    case ChargingState::waiting:
      return "waiting";
    case ChargingState::fault:
      return "fault";
  }
  return "unknown";
}

json ir_json(IrCharacter ir) {
  const auto beams = ir.dock();
  return {{"code", ir.code},
          {"red_buoy", beams.red_buoy},
          {"green_buoy", beams.green_buoy},
          {"force_field", beams.force_field}};
}

double us(std::chrono::nanoseconds d) {
  return static_cast<double>(d.count()) / 1000.0;
}

// ISO 8601 in UTC to the millisecond, as gpsd's TPV "time".
std::string utc_text(std::chrono::system_clock::time_point t) {
  const auto ms = std::chrono::floor<std::chrono::milliseconds>(t);
  const auto day = std::chrono::floor<std::chrono::days>(ms);
  const std::chrono::year_month_day date{day};
  const std::chrono::hh_mm_ss time{ms - day};
  char text[40];
  std::snprintf(text, sizeof text, "%04d-%02u-%02uT%02d:%02d:%02d.%03dZ",
                static_cast<int>(date.year()), static_cast<unsigned>(date.month()),
                static_cast<unsigned>(date.day()), static_cast<int>(time.hours().count()),
                static_cast<int>(time.minutes().count()), static_cast<int>(time.seconds().count()),
                static_cast<int>(time.subseconds().count()));
  return text;
}

// The newest frame's age at the tick the status shows; null before the first frame.
json frame_age_ms(const StatusSnapshot& s) {
  if (s.frame.stamp == TimePoint{} || s.at < s.frame.stamp) return nullptr;
  return std::chrono::duration<double, std::milli>(s.at - s.frame.stamp).count();
}

json pose_json(const core::Pose& p) {
  return {{"x_mm", p.x_mm},
          {"y_mm", p.y_mm},
          {"heading_deg", p.heading_deg},
          {"origin", p.from_dock ? "dock" : "start"}};
}

}  // namespace

json sensors_json(const SensorFrame& f) {
  return {
      {"bump_left", f.bump_left},
      {"bump_right", f.bump_right},
      {"wheel_drop_left", f.wheel_drop_left},
      {"wheel_drop_right", f.wheel_drop_right},
      {"cliff_left", f.cliff_left},
      {"cliff_front_left", f.cliff_front_left},
      {"cliff_front_right", f.cliff_front_right},
      {"cliff_right", f.cliff_right},
      {"light_bump_signals",
       {f.light_bump_left_signal, f.light_bump_front_left_signal, f.light_bump_centre_left_signal,
        f.light_bump_centre_right_signal, f.light_bump_front_right_signal,
        f.light_bump_right_signal}},
      {"ir_omni", ir_json(f.ir_omni)},
      {"ir_left", ir_json(f.ir_left)},
      {"ir_right", ir_json(f.ir_right)},
      {"left_encoder_counts", f.left_encoder_counts},
      {"right_encoder_counts", f.right_encoder_counts},
      {"requested_left_velocity_mm_s", f.requested_left_velocity_mm_s},
      {"requested_right_velocity_mm_s", f.requested_right_velocity_mm_s},
  };
}

namespace {

void overlay_stall(json& j, const ControlWord& control) {
  j["control"] = control.stalled ? "stalled" : "running";
  if (!control.stalled) return;
  j["stalled_in"] = control.stalled_in.empty() ? json(nullptr) : json(control.stalled_in);
  j["fresh"] = false;
  j["action"] = "stop";
  j["drive"] = {{"left_mm_s", 0.0}, {"right_mm_s", 0.0}, {"sent", true}};
}

}  // namespace

json status_json(const StatusSnapshot& s, const std::vector<std::string>& names, LinkState link,
                 const ControlWord& control) {
  const auto& f = s.frame;
  const auto& out = s.output;
  json behaviours = json::array();
  for (std::size_t i = 0; i < s.behaviour_count; ++i) {
    const auto& b = s.behaviours[i];
    behaviours.push_back({{"name", i < names.size() ? names[i] : "?"},
                          {"enabled", b.enabled},
                          {"quarantined", b.quarantined},
                          {"reason", std::string(b.quarantine_reason.data())},
                          {"proposing", b.proposed},
                          {"action", std::string(b.action.view())},
                          {"in_control", static_cast<int>(i) == out.winner}});
  }
  const double percent =
      f.battery_capacity_mah ? 100.0 * f.battery_charge_mah / f.battery_capacity_mah : 0.0;
  json in_control = nullptr;
  if (out.winner >= 0) {
    in_control = {{"behaviour", static_cast<std::size_t>(out.winner) < names.size()
                                    ? names[static_cast<std::size_t>(out.winner)]
                                    : "?"},
                  {"action", std::string(out.action.view())}};
  }
  json j = {
      {"class", "STATUS"},
      {"time", s.wall_at == std::chrono::system_clock::time_point{} ? json(nullptr)
                                                                    : json(utc_text(s.wall_at))},
      {"frame_age_ms", frame_age_ms(s)},
      {"mode", std::string(core::name(out.mode))},
      {"oi_mode", std::string(behave::name(f.oi_mode))},
      {"link", std::string(name(link))},
      {"fresh", out.fresh},
      {"on_dock", f.charging_sources.any()},
      {"charging", f.is_charging()},
      {"charging_state", std::string(charging_state_name(f.charging_state))},
      {"battery",
       {{"voltage_mv", f.voltage_mv},
        {"current_ma", f.current_ma},
        {"charge_mah", f.battery_charge_mah},
        {"capacity_mah", f.battery_capacity_mah},
        {"temperature_c", f.temperature_c},
        {"percent", percent}}},
      {"in_control", in_control},
      {"action", std::string(out.action.view())},
      {"vetoed_by", out.vetoed_by == core::Veto::none
                        ? json(nullptr)
                        : json(std::string(core::name(out.vetoed_by)))},
      {"drive",
       {{"left_mm_s", out.drive.left_mm_s},
        {"right_mm_s", out.drive.right_mm_s},
        {"sent", out.send_drive}}},
      {"pose", pose_json(s.pose)},
      {"behaviours", behaviours},
      {"sensors", sensors_json(f)}};
  overlay_stall(j, control);
  return j;
}

// Why frames were rejected: the packet whose value was impossible, or the jump.
json rejections_json(const oi::RejectionCounts& r) {
  json out = json::object();
  for (std::size_t id = 0; id < r.out_of_range.size(); ++id) {
    if (r.out_of_range[id] == 0) continue;
    const auto packet = oi::packet_info(static_cast<std::uint8_t>(id));
    out[packet ? std::string(packet->name) : "packet_" + std::to_string(id)] = r.out_of_range[id];
  }
  if (r.encoder_jumps) out["encoder_jump"] = r.encoder_jumps;
  if (r.charge_jumps) out["charge_jump"] = r.charge_jumps;
  if (r.slow_value_jumps) out["slow_value_jump"] = r.slow_value_jumps;
  if (r.copy_mismatches) out["copy_mismatch"] = r.copy_mismatches;
  return out;
}

json histogram_json(const core::Histogram& h) {
  return {{"count", h.count()},
          {"p50_us", h.quantile_us(0.5)},
          {"p99_us", h.quantile_us(0.99)},
          {"max_us", us(h.max())},
          {"mean_us", us(h.mean())}};
}

json stats_json(const StatusSnapshot& s, const std::vector<std::string>& names,
                const LinkCounters& link, const ApiCounters& api,
                const core::Histogram& sense_to_act) {
  json behaviours = json::array();
  for (std::size_t i = 0; i < s.behaviour_count; ++i) {
    const auto& b = s.behaviours[i];
    behaviours.push_back({{"name", i < names.size() ? names[i] : "?"},
                          {"steps", b.steps},
                          {"last_step_us", us(b.last_step)},
                          {"mean_step_us", us(b.mean_step)},
                          {"max_step_us", us(b.max_step)},
                          {"held_bytes", b.held_bytes},
                          {"quarantined", b.quarantined}});
  }
  json jitter_buckets = json::array();
  const auto& counts = s.stats.wake_lateness.counts();
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i])
      jitter_buckets.push_back(
          {{"le_us", core::Histogram::bucket_bound_us(i)}, {"count", counts[i]}});
  }
  return {
      {"class", "STATS"},
      {"loop",
       {{"ticks", s.stats.ticks},
        {"missed_cycles", s.stats.missed_cycles},
        {"frame_wakes", s.stats.frame_wakes},
        {"deadline_wakes", s.stats.deadline_wakes},
        {"frames_passed_over", s.stats.frames_passed_over},
        {"commands",
         {{"written_by_control", s.stats.written_on_wire}, {"handed_to_io", s.stats.handed_over}}},
        {"outputs_dropped", s.stats.outputs_dropped},
        {"vetoes",
         {{"wheel_drop", s.stats.vetoes[static_cast<std::size_t>(core::Veto::wheel_drop)]},
          {"cliff", s.stats.vetoes[static_cast<std::size_t>(core::Veto::cliff)]},
          {"bump", s.stats.vetoes[static_cast<std::size_t>(core::Veto::bump)]}}},
        {"wake_lateness", histogram_json(s.stats.wake_lateness)},
        {"wake_lateness_buckets", jitter_buckets},
        {"step_time", histogram_json(s.stats.tick_time)},
        {"sensor_age", histogram_json(s.stats.sensor_age)},
        {"sense_to_act", histogram_json(sense_to_act)}}},
      {"behaviours", behaviours},
      {"link",
       {{"frames", link.parser.frames},
        {"checksum_errors", link.parser.checksum_errors},
        {"frames_rejected", link.rejected.frames_rejected},
        {"rejections", rejections_json(link.rejected)},
        {"hazard_stops", link.hazard_stops},
        {"stream_copies", link.stream_copies},
        {"layout_errors", link.parser.layout_errors},
        {"bytes_skipped", link.parser.bytes_skipped},
        {"bytes_read", link.bytes_read},
        {"commands_written", link.commands_written},
        {"stream_requests", link.stream_requests},
        {"reconnects", link.reconnects}}},
      {"api",
       {{"clients", api.clients},
        {"accepted", api.accepted},
        {"refused_full", api.refused_full},
        {"requests", api.requests},
        {"errors", api.errors},
        {"denied", api.denied},
        {"dropped_slow", api.dropped_slow},
        {"refused_per_user", api.refused_per_user},
        {"closed_idle", api.closed_idle},
        {"accept_errors", api.accept_errors}}},
      {"log", {{"lines_dropped", log_lines_dropped()}}}};
}

}  // namespace behave::io
