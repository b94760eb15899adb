// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/serve.hpp"

#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "behave/oi/frame_digest.hpp"
#include "behave/sim/pty.hpp"
#include "behave/sim/svg.hpp"

namespace behave::sim {
namespace {

using WallClock = std::chrono::steady_clock;

// Past this the host has stopped reading; what it never read is dropped, as on a wire.
constexpr std::size_t max_pending_bytes = 64 * 1024;

// The robot's side of the cable: bytes waiting for the wire, and the pty while plugged in.
// The line speed the host set (a pty keeps it, though it sends at any speed); 0 if unknown.
unsigned host_baud(int slave_fd) {
  termios t{};
  if (::tcgetattr(slave_fd, &t) != 0) return 0;
  switch (::cfgetospeed(&t)) {
    case B19200:
      return 19200;
    case B57600:
      return 57600;
    case B115200:
      return 115200;
    default:
      return 0;
  }
}

class Cable {
 public:
  Cable(const ServeOptions& options) : options_(options) {}

  bool plug() {
    auto pty = Pty::open(options_.link_path);
    if (!pty) {
      std::cerr << "behave-sim: " << pty.error() << '\n';
      return false;
    }
    pty_ = std::move(*pty);
    last_release_ = WallClock::now();
    return true;
  }
  void unplug() {
    pty_.close();
    pending_.clear();
    inbound_.clear();
    adapter_.clear();
  }
  bool plugged() const { return pty_.is_open(); }

  void read_into(Simulation& sim, WallClock::time_point now) {
    std::uint8_t buffer[512];
    while (plugged()) {
      const ssize_t n = ::read(pty_.master_fd(), buffer, sizeof buffer);
      if (n <= 0) break;  // EAGAIN
      bytes_from_host_ += static_cast<std::uint64_t>(n);
      if (!options_.wire_both_ways) {
        sim.receive(std::span(buffer, static_cast<std::size_t>(n)));
        continue;
      }
      // Each byte arrives a byte's wire time after the one before it (or after now).
      for (ssize_t i = 0; i < n; ++i) {
        inbound_free_at_ = std::max(inbound_free_at_, now) + byte_time();
        inbound_.push_back({inbound_free_at_, buffer[i]});
      }
    }
    deliver_arrived(sim, now);
  }
  // When the next host byte reaches the robot, if one is on the wire.
  std::optional<WallClock::time_point> next_arrival() const {
    if (inbound_.empty()) return std::nullopt;
    return inbound_.front().first;
  }
  unsigned baud() const { return plugged() ? host_baud(pty_.slave_fd()) : 0; }
  // Whether a host's exclusive hold on the device (TIOCEXCL, as behaved claims it) began or
  // ended since the last call, for the echo that shows behaved reopening the port. A claim
  // counts once the host has written after it: a host sets the line's speed after it takes
  // the device and before it writes, so the speed echoed with it is the one the host set.
  std::optional<bool> claim_changed() {
    const bool claimed = host_claimed();
    if (!claimed) bytes_while_unclaimed_ = bytes_from_host_;
    const bool wrote_since = bytes_from_host_ > bytes_while_unclaimed_;
    if (claimed == claim_echoed_ || (claimed && !wrote_since)) return std::nullopt;
    claim_echoed_ = claimed;
    return claimed;
  }

  // A frame is among the bytes queued next; its last byte is the last of them (frames are
  // what the robot sends; nothing else is queued behind one within a step).
  void frame_queued() { frame_queued_ = true; }

  void queue(const oi::Bytes& bytes) {
    if (plugged()) pending_.insert(pending_.end(), bytes.begin(), bytes.end());
  }

  // Writes what the wire rate allows by now; bytes nobody can take are lost, as on a wire.
  void release(WallClock::time_point now) {
    if (!plugged() || pending_.empty()) {
      last_release_ = now;
      if (plugged() && !adapter_.empty()) through_adapter(0, now);  // its timer may be up
      return;
    }
    std::size_t allowed = pending_.size();
    if (options_.pace_bytes) {
      const double elapsed = std::chrono::duration<double>(now - last_release_).count();
      allowed = static_cast<std::size_t>(elapsed * wire_bytes_per_s * options_.speed);
      if (allowed == 0) return;
      allowed = std::min(allowed, pending_.size());
      last_release_ = now;
    }
    if (options_.adapter_latency_ms > 0) {
      through_adapter(allowed, now);
      return;
    }
    write_out(pending_, allowed);
  }

  // Bytes off the wire wait in the adapter until a packet is full or its timer runs out.
  void through_adapter(std::size_t off_the_wire, WallClock::time_point now) {
    if (adapter_.empty() && off_the_wire > 0) adapter_since_ = now;
    adapter_.insert(adapter_.end(), pending_.begin(),
                    pending_.begin() + static_cast<long>(off_the_wire));
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(off_the_wire));
    while (adapter_.size() >= adapter_packet_bytes)
      if (!write_out(adapter_, adapter_packet_bytes)) break;
    if (!adapter_.empty() && now >= adapter_deadline()) write_out(adapter_, adapter_.size());
  }
  WallClock::time_point adapter_deadline() const {
    return adapter_since_ + std::chrono::duration_cast<WallClock::duration>(
                                std::chrono::duration<double, std::milli>(
                                    options_.adapter_latency_ms / options_.speed));
  }

  // Writes up to `count` bytes of `from` to the pty; false when the pty took none.
  bool write_out(std::deque<std::uint8_t>& from, std::size_t count) {
    std::uint8_t chunk[4096];
    count = std::min({count, sizeof chunk, from.size()});
    std::copy(from.begin(), from.begin() + static_cast<long>(count), chunk);
    // A full pty buffer (the host is not reading) keeps the rest for later, in order.
    const ssize_t written = ::write(pty_.master_fd(), chunk, count);
    if (written > 0) from.erase(from.begin(), from.begin() + written);
    if (&from == &adapter_ && written > 0) adapter_since_ = WallClock::now();
    if (written > 0 && pending_.empty() && adapter_.empty() && frame_queued_) echo_frame_out();
    if (from.size() > max_pending_bytes) from.clear();  // nobody is listening
    return written > 0;
  }

  bool has_pending() const { return !pending_.empty() || !adapter_.empty(); }
  int fd() const { return pty_.master_fd(); }

 private:
  WallClock::duration byte_time() const {
    return std::chrono::duration_cast<WallClock::duration>(
        std::chrono::duration<double>(1.0 / (wire_bytes_per_s * options_.speed)));
  }
  void deliver_arrived(Simulation& sim, WallClock::time_point now) {
    std::vector<std::uint8_t> arrived;
    while (!inbound_.empty() && inbound_.front().first <= now) {
      arrived.push_back(inbound_.front().second);
      inbound_.pop_front();
    }
    if (!arrived.empty()) sim.receive(arrived);
  }

  bool host_claimed() const {
    int exclusive = 0;
    return plugged() && ::ioctl(pty_.slave_fd(), TIOCGEXCL, &exclusive) == 0 && exclusive != 0;
  }

  const ServeOptions& options_;
  Pty pty_;
  std::deque<std::uint8_t> pending_;
  std::deque<std::pair<WallClock::time_point, std::uint8_t>> inbound_;  // host bytes on the wire
  WallClock::time_point inbound_free_at_{};
  std::uint64_t bytes_from_host_ = 0;  // every byte read from the host, for the claim echo
  std::uint64_t bytes_while_unclaimed_ = 0;
  bool claim_echoed_ = false;
  std::deque<std::uint8_t> adapter_;  // off the wire, waiting in the USB adapter
  WallClock::time_point adapter_since_{};
  void echo_frame_out() {
    frame_queued_ = false;
    if (!options_.echo_frames) return;
    const double wall = std::chrono::duration<double>(WallClock::now().time_since_epoch()).count();
    std::printf("frame wall=%.6f\n", wall);
  }

  WallClock::time_point last_release_;
  bool frame_queued_ = false;
};

bool in_window(double t, double at, double length) {
  return at >= 0 && t >= at && t < at + length;
}

void write_svg(const Simulation& sim, const std::string& path) {
  std::ofstream out(path);
  out << render_svg(sim.world(), sim.trace(), sim.labels(), sim.events());
  if (!out) std::cerr << "behave-sim: cannot write " << path << '\n';
}

// One line per command: "rx t=SECONDS op=OPCODE data=B,B,... mode=MODE wall=SECONDS"; wall
// is CLOCK_MONOTONIC when the command was taken off the pty (for timing from outside).
void echo_commands(Simulation& sim) {
  sim.observe_commands([](SimDuration at, const oi::RobotCommand& c, OiMode mode) {
    const double wall = std::chrono::duration<double>(WallClock::now().time_since_epoch()).count();
    std::printf("rx t=%.3f op=%u data=", std::chrono::duration<double>(at).count(), c.opcode);
    for (std::size_t i = 0; i < c.data.size(); ++i)
      std::printf(i ? ",%u" : "%u", c.data[i]);
    std::printf(" mode=%s wall=%.6f\n", std::string(name(mode)).c_str(), wall);
    std::fflush(stdout);
  });
}

// One line per event: "event t=SECONDS NAME wall=SECONDS" (wall: when it was echoed).
std::size_t echo_events(const Simulation& sim, std::size_t from) {
  const auto& events = sim.events();
  const double wall = std::chrono::duration<double>(WallClock::now().time_since_epoch()).count();
  for (std::size_t i = from; i < events.size(); ++i) {
    if (events[i].kind == EventKind::unknown_opcode) continue;
    std::printf("event t=%.3f %s wall=%.6f\n", std::chrono::duration<double>(events[i].at).count(),
                std::string(name(events[i].kind)).c_str(), wall);
  }
  if (events.size() > from) std::fflush(stdout);
  return events.size();
}

// "event t=SECONDS host_claimed|host_released baud=N wall=SECONDS": a host took the device
// exclusively (at the speed it set), or let it go.
void echo_host(const Simulation& sim, bool claimed, unsigned baud) {
  const double wall = std::chrono::duration<double>(WallClock::now().time_since_epoch()).count();
  std::printf("event t=%.3f %s baud=%u wall=%.6f\n",
              std::chrono::duration<double>(sim.now()).count(),
              claimed ? "host_claimed" : "host_released", baud, wall);
  std::fflush(stdout);
}

}  // namespace

int serve(Simulation& sim, const ServeOptions& options, const std::atomic<bool>& stop) {
  Cable cable(options);
  if (!cable.plug()) return 1;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> frame_trace(nullptr, std::fclose);
  if (!options.trace_frames_path.empty()) {
    frame_trace.reset(std::fopen(options.trace_frames_path.c_str(), "w"));
    if (!frame_trace) {
      std::cerr << "behave-sim: cannot write " << options.trace_frames_path << '\n';
      return 1;
    }
  }
  sim.on_frame_sent([&cable, file = frame_trace.get()](std::span<const std::uint8_t> frame) {
    cable.frame_queued();
    if (file)
      std::fprintf(file, "%016llx\n", static_cast<unsigned long long>(oi::frame_digest(frame)));
  });
  if (frame_trace) {
    sim.on_reply_sent([file = frame_trace.get()](std::span<const std::uint8_t> as_frame) {
      std::fprintf(file, "%016llx\n", static_cast<unsigned long long>(oi::frame_digest(as_frame)));
    });
  }
  std::cout << "device: " << options.link_path << std::endl;
  if (options.echo) echo_commands(sim);
  std::size_t events_echoed = 0;
  const auto start = WallClock::now();
  const auto& faults = sim.faults();
  while (!stop.load()) {
    const auto now = WallClock::now();
    const auto sim_target = std::chrono::duration_cast<SimDuration>(
        std::chrono::duration<double>(now - start) * options.speed);
    const double t = std::chrono::duration<double>(sim.now()).count();
    if (options.duration_s > 0 && t >= options.duration_s) break;
    const bool unplugged = in_window(t, faults.unplug_at_s, faults.unplug_for_s);
    if (unplugged && cable.plugged()) cable.unplug();
    if (!unplugged && !cable.plugged() && !cable.plug()) return 1;
    cable.read_into(sim, now);
    if (options.echo) {
      if (const auto claimed = cable.claim_changed()) echo_host(sim, *claimed, cable.baud());
    }
    if (sim_target > sim.now()) sim.step(sim_target - sim.now());
    cable.queue(sim.take_output());
    if (options.echo) events_echoed = echo_events(sim, events_echoed);
    cable.release(now);
    // Wake at the next physics step, or sooner while bytes are on their way out.
    const auto next_step = start + std::chrono::duration_cast<WallClock::duration>(
                                       (sim.now() + physics_step) / options.speed);
    auto wait = std::chrono::duration_cast<std::chrono::nanoseconds>(next_step - WallClock::now());
    if (cable.has_pending()) wait = std::min(wait, std::chrono::nanoseconds(250'000));
    if (const auto arrival = cable.next_arrival())
      wait = std::min(
          wait, std::chrono::duration_cast<std::chrono::nanoseconds>(*arrival - WallClock::now()));
    wait = std::max(wait, std::chrono::nanoseconds(0));
    pollfd fds{cable.fd(), POLLIN, 0};
    const timespec timeout{static_cast<time_t>(wait.count() / 1'000'000'000),
                           static_cast<long>(wait.count() % 1'000'000'000)};
    ::ppoll(&fds, cable.plugged() ? 1 : 0, &timeout, nullptr);
  }
  if (!options.svg_path.empty()) write_svg(sim, options.svg_path);
  return 0;
}

}  // namespace behave::sim
