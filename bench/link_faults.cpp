// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Frames proven before use, measured: FRAMES robot frames (default 10^6) of the default
// packet list go through one fault at a time (1% of bytes dropped, inserted or substituted;
// 1% of frames with a corrupt checksum) into the real SensorStream (parser, range checks,
// decoder, plausibility). Every frame it accepts is checked against the set of frames that
// were sent: a frame accepted that was never sent is a failure. Also: the cost of the
// checks per frame, against the parser and decoder alone.
// COPIES (default 2) is robot.stream_copies: each packet sent once, or twice with both copies
// required to agree.
//   build/bench/bench_link_faults [FRAMES] [COPIES]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <unordered_set>
#include <vector>

#include "behave/oi/packets.hpp"
#include "behave/oi/sensor_encode.hpp"
#include "behave/oi/sensor_stream.hpp"
#include "behave/oi/stream_copies.hpp"

using namespace behave;

namespace {

constexpr std::uint8_t ir_codes[] = {0, 161, 164, 165, 168, 169, 172, 173};

// A plausible robot: encoders advance a little each frame, the battery drains slowly.
std::vector<SensorFrame> robot_frames(std::size_t n, std::mt19937_64& rng) {
  std::vector<SensorFrame> out(n);
  std::uniform_int_distribution<int> signal(0, 4095), step(0, 16), bit(0, 1), ir(0, 7);
  std::uint16_t left = 0, right = 0;
  for (std::size_t i = 0; i < n; ++i) {
    auto& f = out[i];
    left = static_cast<std::uint16_t>(left + step(rng));
    right = static_cast<std::uint16_t>(right + step(rng));
    f.left_encoder_counts = left;
    f.right_encoder_counts = right;
    f.light_bump_left_signal = static_cast<std::uint16_t>(signal(rng));
    f.light_bump_centre_left_signal = static_cast<std::uint16_t>(signal(rng));
    f.light_bump_right_signal = static_cast<std::uint16_t>(signal(rng));
    f.bump_left = bit(rng) && bit(rng);
    f.cliff_front_left = bit(rng) && bit(rng) && bit(rng);
    f.ir_omni = {ir_codes[ir(rng)]};
    f.ir_left = {ir_codes[ir(rng)]};
    f.oi_mode = OiMode::safe;
    f.voltage_mv = 16000;
    f.current_ma = -300;
    f.temperature_c = 22;
    f.battery_charge_mah = static_cast<std::uint16_t>(2000 - i / 100000);
    f.battery_capacity_mah = 2600;
    f.requested_left_velocity_mm_s = 200;
    f.requested_right_velocity_mm_s = 200;
  }
  return out;
}

enum class Fault { drop, insert, substitute, checksum };
const char* name(Fault f) {
  switch (f) {
    case Fault::drop:
      return "1% bytes dropped";
    case Fault::insert:
      return "1% bytes inserted";
    case Fault::substitute:
      return "1% bytes substituted";
    case Fault::checksum:
      return "1% frames, checksum corrupt";
  }
  return "?";
}

std::vector<std::uint8_t> with_fault(const std::vector<std::vector<std::uint8_t>>& frames,
                                     Fault fault, std::mt19937_64& rng) {
  std::bernoulli_distribution hit(0.01);
  std::uniform_int_distribution<int> any_byte(0, 255);
  std::vector<std::uint8_t> out;
  out.reserve(frames.size() * (frames.front().size() + 2));
  for (const auto& frame : frames) {
    if (fault == Fault::checksum) {
      auto copy = frame;
      if (hit(rng)) copy.back() = static_cast<std::uint8_t>(copy.back() + 1 + any_byte(rng) % 255);
      out.insert(out.end(), copy.begin(), copy.end());
      continue;
    }
    for (auto b : frame) {
      if (!hit(rng)) {
        out.push_back(b);
      } else if (fault == Fault::insert) {
        out.push_back(b);
        out.push_back(static_cast<std::uint8_t>(any_byte(rng)));
      } else if (fault == Fault::substitute) {
        out.push_back(static_cast<std::uint8_t>(any_byte(rng)));
      }  // drop: nothing
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  std::mt19937_64 rng(2026);
  const int copies = argc > 2 ? std::atoi(argv[2]) : 2;
  const auto request = oi::stream_request(oi::default_stream_packets, copies);
  const auto ids = std::span<const std::uint8_t>(request);
  const auto frames = robot_frames(n, rng);
  std::vector<std::vector<std::uint8_t>> wire;
  std::unordered_set<std::string> sent;
  wire.reserve(n);
  for (const auto& f : frames) {
    wire.push_back(oi::encode_stream_frame(ids, f));
    sent.emplace(wire.back().begin(), wire.back().end());
  }
  const std::size_t frame_bytes = wire[0].size();
  std::printf("%zu frames of %zu bytes (%zu packets each, %d cop%s)\n\n", n, frame_bytes,
              ids.size(), copies, copies == 1 ? "y" : "ies");
  std::printf(
      "| fault | frames accepted | never sent, accepted | rejected (checks) | checksum errors |\n");
  std::printf("|---|---|---|---|---|\n");
  int failures = 0;
  for (Fault fault : {Fault::drop, Fault::insert, Fault::substitute, Fault::checksum}) {
    const auto bytes = with_fault(wire, fault, rng);
    oi::SensorStream stream(ids);
    std::size_t accepted = 0, forged = 0, last_match = 0;
    const bool diagnose = std::getenv("BEHAVE_DIAGNOSE") != nullptr;
    const auto frame_ms = std::chrono::milliseconds(15);
    std::size_t t = 0;
    for (std::size_t at = 0; at < bytes.size(); at += 64) {  // about a read's worth at a time
      const auto chunk = std::span(bytes).subspan(at, std::min<std::size_t>(64, bytes.size() - at));
      stream.feed(chunk, TimePoint(frame_ms * (t++ * 64 / frame_bytes)), [&](const SensorFrame& f) {
        ++accepted;
        const auto again = oi::encode_stream_frame(ids, f);
        if (sent.contains(std::string(again.begin(), again.end()))) {
          for (std::size_t k = last_match; k < std::min(n, last_match + 64); ++k) {
            if (wire[k] == again) {
              last_match = k;
              break;
            }
          }
          return;
        }
        ++forged;
        if (!diagnose) return;
        // Which bytes differ from the nearest frame that was sent.
        std::size_t best = last_match;
        int best_diff = 1 << 30;
        for (std::size_t k = last_match; k < std::min(n, last_match + 64); ++k) {
          int diff = 0;
          for (std::size_t b = 0; b < again.size(); ++b)
            diff += again[b] != wire[k][b];
          if (diff < best_diff) best_diff = diff, best = k;
        }
        std::printf("forged (frame %zu):", best);
        for (std::size_t b = 0; b < again.size(); ++b)
          if (again[b] != wire[best][b])
            std::printf(" byte %zu %d->%d", b, wire[best][b], again[b]);
        std::printf("\n");
      });
    }
    failures += forged != 0;
    std::printf("| %s | %zu | %zu | %llu | %llu |\n", name(fault), accepted, forged,
                static_cast<unsigned long long>(stream.rejected().frames_rejected),
                static_cast<unsigned long long>(stream.stats().checksum_errors));
  }
  // Before: group 100 (one id byte) through the parser and decoder alone, as behaved did.
  {
    const std::uint8_t group_100[] = {100};
    std::vector<std::vector<std::uint8_t>> old_wire;
    std::unordered_set<std::string> old_sent;
    for (const auto& f : frames) {
      old_wire.push_back(oi::encode_stream_frame(group_100, f));
      old_sent.emplace(old_wire.back().begin(), old_wire.back().end());
    }
    std::printf("\nbefore (group 100, checksum and layout only):\n\n");
    std::printf("| fault | frames accepted | never sent, accepted |\n|---|---|---|\n");
    for (Fault fault : {Fault::drop, Fault::insert, Fault::substitute, Fault::checksum}) {
      const auto bytes = with_fault(old_wire, fault, rng);
      oi::StreamParser parser(group_100);
      std::size_t accepted = 0, forged = 0;
      for (std::size_t at = 0; at < bytes.size(); at += 64) {
        for (const auto& fr : parser.feed(
                 std::span(bytes).subspan(at, std::min<std::size_t>(64, bytes.size() - at)))) {
          SensorFrame f;
          if (!oi::decode_stream_payload(fr.payload(), f)) continue;
          ++accepted;
          const auto again = oi::encode_stream_frame(group_100, f);
          forged += !old_sent.contains(std::string(again.begin(), again.end()));
        }
      }
      std::printf("| %s | %zu | %zu |\n", name(fault), accepted, forged);
    }
  }
  // The checks' cost: the same clean bytes through the parser and decoder alone, and
  // through the whole SensorStream.
  std::vector<std::uint8_t> clean;
  for (const auto& w : wire)
    clean.insert(clean.end(), w.begin(), w.end());
  const auto time_ns_per_frame = [&](auto&& run) {
    const auto start = std::chrono::steady_clock::now();
    run();
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start)
               .count() /
           static_cast<double>(n);
  };
  std::size_t sink = 0;
  const double bare = time_ns_per_frame([&] {
    oi::StreamParser parser(ids);
    for (std::size_t at = 0; at < clean.size(); at += 4096) {
      for (const auto& fr : parser.feed(
               std::span(clean).subspan(at, std::min<std::size_t>(4096, clean.size() - at)))) {
        SensorFrame f;
        sink += oi::decode_stream_payload(fr.payload(), f);
      }
    }
  });
  const double checked = time_ns_per_frame([&] {
    oi::SensorStream stream(ids);
    std::size_t t = 0;
    for (std::size_t at = 0; at < clean.size(); at += 4096) {
      const auto chunk =
          std::span(clean).subspan(at, std::min<std::size_t>(4096, clean.size() - at));
      stream.feed(chunk, TimePoint(std::chrono::milliseconds(15) * (t++ * 4096 / frame_bytes)),
                  [&](const SensorFrame&) { ++sink; });
    }
  });
  std::printf(
      "\nper frame: parser + decoder %.0f ns, with the copy, range and plausibility checks %.0f ns "
      "(+%.0f ns); %zu\n",
      bare, checked, checked - bare, sink % 2);
  return failures == 0 ? 0 : 1;
}
