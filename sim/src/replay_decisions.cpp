// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behave-sim run --replay: a recording's frames and API changes through today's controller
// and plugins, tick for tick, each decision compared with the recorded one. This is how "it
// failed on my robot" becomes a test: record it, fix the behaviour, replay until it agrees.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "behave/alloc/held_bytes.hpp"
#include "behave/core/api_request.hpp"
#include "behave/core/behaviour_set.hpp"
#include "behave/core/decision_text.hpp"
#include "behave/oi/opcodes.hpp"
#include "behave/oi/sensor_stream.hpp"
#include "behave/sim/recording_file.hpp"
#include "behave/sim/run_command.hpp"

namespace behave::sim {

namespace {

// The replayed ticks' clock: the recording's.
thread_local std::chrono::nanoseconds replay_clock{0};
std::chrono::nanoseconds replay_now() {
  return replay_clock;
}

struct Replayed {
  std::uint64_t decisions = 0, same = 0, frames = 0, requests = 0;
  std::chrono::nanoseconds first{}, last{};
  std::vector<nlohmann::json> differences;  // the first few
};

// A recorded API change as the daemon's ControlApi handed it to the control thread.
std::optional<core::ControlRequest> api_change(std::string_view text,
                                               const std::vector<std::string>& names) {
  const auto r = core::parse_api_request(text);
  if (!r) return std::nullopt;
  auto c = core::to_control_request(*r, names);
  if (!c) return std::nullopt;
  return *c;
}

class DecisionReplay {
 public:
  DecisionReplay(const core::Config& config, std::string plugin_dir)
      : config_(config), plugin_dir_(std::move(plugin_dir)) {
    for (const auto& b : config.behaviours)
      names_.push_back(b.name);
  }

  Status meta(const oi::Record& r) {
    const auto j = nlohmann::json::parse(r.text(), nullptr, false);
    if (!j.is_object()) return Error{"its meta record is not JSON"};
    seed_ = j.value("seed", std::uint64_t{0});
    if (!j.contains("seed")) std::cerr << "behave-sim: the recording names no seed; using 0\n";
    const auto packets = j.value("stream_packets", std::vector<std::uint8_t>{});
    const int copies = j.value("stream_copies", 2);
    if (packets.empty()) return Error{"its meta record has no stream_packets"};
    stream_.expect(oi::stream_request(packets, copies));
    const auto recorded = j.value("behaviours", std::vector<std::string>{});
    if (recorded != names_)
      std::cerr << "behave-sim: the recording's behaviours differ from the config's; the "
                   "decisions name the config's\n";
    return {};
  }

  void from_robot(const oi::Record& r) {
    stream_.feed(r.payload, TimePoint(r.at), [this](const SensorFrame& f) {
      frame_ = f;
      ++done_.frames;
    });
  }

  // The daemon's start-up Query List (149): its reply is the next bytes, as the daemon read them.
  void to_robot(const oi::Record& r) {
    if (!r.payload.empty() && r.payload[0] == static_cast<std::uint8_t>(oi::Opcode::query_list))
      stream_.await_reply();
  }

  void request(const oi::Record& r) {
    if (auto c = api_change(r.text(), names_)) {
      c->ticket = ++tickets_;
      pending_.push_back(*c);
      ++done_.requests;
    }
  }

  Status decision(const oi::Record& r) {
    const std::string recorded(r.text());
    if (!controller_) {
      if (auto built = start(recorded); !built) return built;
      done_.first = r.at;
    }
    replay_clock = r.at;
    const auto out = controller_->step(frame_, TimePoint(r.at), pending_);
    pending_.clear();
    const auto now = core::decision_text(out, names_);
    ++done_.decisions;
    done_.last = r.at;
    if (now == recorded) {
      ++done_.same;
    } else if (done_.differences.size() < 10) {
      done_.differences.push_back(
          {{"tick", done_.decisions},
           {"at_s", std::chrono::duration<double>(r.at - done_.first).count()},
           {"recorded", recorded},
           {"now", now}});
    }
    return {};
  }

  const Replayed& done() const { return done_; }

 private:
  // The controller starts in the mode of the first recorded decision.
  Status start(const std::string& first_decision) {
    auto behaviours = core::build_behaviours(config_, plugin_dir_, false);
    if (!behaviours) return Error{behaviours.error()};
    auto settings = core::controller_config(config_, seed_);
    const auto mode = first_decision.substr(0, first_decision.find(' '));
    settings.start_mode = core::parse_start_mode(mode).value_or(core::DaemonMode::automatic);
    controller_.emplace(settings, std::move(*behaviours), replay_now);
    controller_->meter_held_bytes(alloc::thread_held_bytes);
    return {};
  }

  const core::Config& config_;
  std::string plugin_dir_;
  std::vector<std::string> names_;
  std::uint64_t seed_ = 0;
  oi::SensorStream stream_;
  SensorFrame frame_;
  std::vector<core::ControlRequest> pending_;
  std::uint32_t tickets_ = 0;
  std::optional<core::Controller> controller_;
  Replayed done_;
};

void print_replay(const RunOptions& o, const Replayed& d) {
  const double span = std::chrono::duration<double>(d.last - d.first).count();
  const double percent = d.decisions ? 100.0 * static_cast<double>(d.same) / d.decisions : 0.0;
  if (o.json) {
    std::cout << nlohmann::json{{"class", "REPLAY"},        {"recording", o.replay_path},
                                {"decisions", d.decisions}, {"same", d.same},
                                {"frames", d.frames},       {"requests", d.requests},
                                {"span_s", span},           {"differences", d.differences}}
                     .dump()
              << '\n';
    return;
  }
  std::printf(
      "replayed %llu decisions of %s (%.1f s, %llu frames, %llu requests): %llu the same "
      "(%.1f%%)\n",
      static_cast<unsigned long long>(d.decisions), o.replay_path.c_str(), span,
      static_cast<unsigned long long>(d.frames), static_cast<unsigned long long>(d.requests),
      static_cast<unsigned long long>(d.same), percent);
  for (const auto& diff : d.differences)
    std::printf("  tick %llu at %.3f s: recorded '%s', now '%s'\n",
                static_cast<unsigned long long>(diff["tick"].get<std::uint64_t>()),
                diff["at_s"].get<double>(), diff["recorded"].get<std::string>().c_str(),
                diff["now"].get<std::string>().c_str());
}

}  // namespace

int replay_decisions_command(const RunOptions& o) {
  auto config = core::load_config(o.config_path);
  if (!config) {
    std::cerr << "behave-sim: " << config.error() << '\n';
    return 1;
  }
  RecordingFile file(o.replay_path);
  if (!file.opened()) {
    std::cerr << "behave-sim: cannot read " << o.replay_path << '\n';
    return 1;
  }
  DecisionReplay replay(*config, o.plugin_dir);
  bool meta_seen = false;
  while (auto r = file.next()) {
    Status status;
    switch (r->kind) {
      case oi::RecordKind::meta:
        status = meta_seen ? Status{} : replay.meta(*r);
        meta_seen = true;
        break;
      case oi::RecordKind::from_robot:
        if (meta_seen) replay.from_robot(*r);
        break;
      case oi::RecordKind::to_robot:
        if (meta_seen) replay.to_robot(*r);
        break;
      case oi::RecordKind::request:
        replay.request(*r);
        break;
      case oi::RecordKind::decision:
        if (meta_seen) status = replay.decision(*r);
        break;
      default:
        break;
    }
    if (!status) {
      std::cerr << "behave-sim: " << o.replay_path << ": " << status.error() << '\n';
      return 1;
    }
  }
  if (!meta_seen) {
    std::cerr << "behave-sim: " << o.replay_path << ": no meta record\n";
    return 1;
  }
  if (const auto ended = file.ended(); !ended.empty())
    std::cerr << "behave-sim: " << o.replay_path << ": " << ended
              << " (the records before it were replayed)\n";
  print_replay(o, replay.done());
  return replay.done().same == replay.done().decisions && replay.done().decisions > 0 ? 0 : 1;
}

}  // namespace behave::sim
