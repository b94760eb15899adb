// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "format.hpp"

#include <iomanip>
#include <sstream>

namespace behave::cli {

using nlohmann::json;

namespace {

void row(std::ostream& out, const std::string& key, const std::string& value) {
  out << std::left << std::setw(14) << key << value << '\n';
}

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

std::string battery(const json& s) {
  const auto& b = s.value("battery", json::object());
  return fixed(b.value("percent", 0.0), 0) + "%  " + fixed(b.value("voltage_mv", 0) / 1000.0, 2) +
         " V  " + std::to_string(b.value("current_ma", 0)) + " mA  " +
         std::to_string(b.value("temperature_c", 0)) + " °C";
}

std::string dock(const json& s) {
  if (s.value("charging", false)) return "charging (" + s.value("charging_state", "") + ")";
  return s.value("on_dock", false) ? "on the contacts" : "off the dock";
}

std::string in_control(const json& s) {
  const auto& c = s.value("in_control", json());
  if (c.is_null()) return s.value("action", "stop");
  return c.value("behaviour", "?") + ": " + c.value("action", "");
}

std::string pose(const json& s) {
  const auto& p = s.value("pose", json::object());
  return "x " + fixed(p.value("x_mm", 0.0), 0) + " mm  y " + fixed(p.value("y_mm", 0.0), 0) +
         " mm  heading " + fixed(p.value("heading_deg", 0.0), 0) + "°  (from the " +
         (p.value("origin", "") == "dock" ? "dock" : "daemon's start") + ")";
}

std::string link(const json& s) {
  std::string text = s.value("link", "?") + (s.value("fresh", false) ? "" : " (sensors stale)");
  const auto& age = s.value("frame_age_ms", json());
  if (age.is_number()) text += "  newest frame " + fixed(age.get<double>(), 0) + " ms old";
  return text;
}

std::string timing(const json& h) {
  return "p50 " + fixed(h.value("p50_us", 0.0), 0) + " us  p99 " +
         fixed(h.value("p99_us", 0.0), 0) + " us  max " + fixed(h.value("max_us", 0.0), 0) + " us";
}

}  // namespace

std::string format_status(const json& s) {
  std::ostringstream out;
  row(out, "mode", s.value("mode", "?"));
  row(out, "oi mode", s.value("oi_mode", "?"));
  row(out, "link", link(s));
  row(out, "battery", battery(s));
  row(out, "dock", dock(s));
  row(out, "in control", in_control(s));
  const auto& d = s.value("drive", json::object());
  row(out, "drive",
      "left " + fixed(d.value("left_mm_s", 0.0), 0) + " mm/s  right " +
          fixed(d.value("right_mm_s", 0.0), 0) + " mm/s");
  row(out, "pose", pose(s));
  out << '\n'
      << std::left << std::setw(22) << "behaviour" << std::setw(9) << "enabled" << std::setw(13)
      << "state"
      << "action\n";
  for (const auto& b : s.value("behaviours", json::array())) {
    std::string state = b.value("quarantined", false)  ? "quarantined"
                        : b.value("in_control", false) ? "in control"
                        : b.value("proposing", false)  ? "outranked"
                                                       : "idle";
    std::string action =
        b.value("quarantined", false) ? b.value("reason", "") : b.value("action", "");
    out << std::left << std::setw(22) << b.value("name", "?") << std::setw(9)
        << (b.value("enabled", false) ? "yes" : "no") << std::setw(13) << state << action << '\n';
  }
  return out.str();
}

std::string format_status_line(const json& s) {
  return "mode " + s.value("mode", "?") + " | oi " + s.value("oi_mode", "?") + " | link " +
         s.value("link", "?") + " | battery " + battery(s) + " | dock " + dock(s) + " | " +
         in_control(s);
}

std::string format_stats(const json& s) {
  std::ostringstream out;
  const auto& loop = s.value("loop", json::object());
  row(out, "ticks",
      std::to_string(loop.value("ticks", 0)) + " (" +
          std::to_string(loop.value("missed_cycles", 0)) + " missed cycles)");
  row(out, "wake jitter", timing(loop.value("wake_lateness", json::object())));
  row(out, "step time", timing(loop.value("step_time", json::object())));
  row(out, "sensor age", timing(loop.value("sensor_age", json::object())));
  row(out, "sense-to-act", timing(loop.value("sense_to_act", json::object())));
  const auto& link = s.value("link", json::object());
  row(out, "link",
      std::to_string(link.value("frames", 0)) + " frames, " +
          std::to_string(link.value("checksum_errors", 0)) + " checksum errors, " +
          std::to_string(link.value("bytes_skipped", 0)) + " bytes skipped, " +
          std::to_string(link.value("reconnects", 0)) + " reconnects");
  const auto& api = s.value("api", json::object());
  row(out, "api",
      std::to_string(api.value("clients", 0)) + " clients, " +
          std::to_string(api.value("requests", 0)) + " requests, " +
          std::to_string(api.value("errors", 0)) + " errors, " +
          std::to_string(api.value("denied", 0)) + " denied, " +
          std::to_string(api.value("dropped_slow", 0)) + " dropped");
  out << '\n'
      << std::left << std::setw(22) << "behaviour" << std::setw(12) << "steps" << std::setw(12)
      << "mean us"
      << "max us\n";
  for (const auto& b : s.value("behaviours", json::array())) {
    out << std::left << std::setw(22) << b.value("name", "?") << std::setw(12)
        << b.value("steps", 0) << std::setw(12) << fixed(b.value("mean_step_us", 0.0), 1)
        << fixed(b.value("max_step_us", 0.0), 1) << '\n';
  }
  return out.str();
}

std::string format_event(const json& e) {
  std::string text = "event: " + e.value("event", "?");
  if (e.contains("behaviour")) text += " (" + e.value("behaviour", "") + ")";
  if (e.contains("mode")) text += ", mode " + e.value("mode", "");
  if (e.contains("message")) text += ": " + e.value("message", "");
  return text;
}

}  // namespace behave::cli
