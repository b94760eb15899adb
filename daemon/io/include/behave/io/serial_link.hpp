// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The serial link to the robot's OI (Asio serial_port, 115200 8N1 raw): the start-up
// sequence, the stream and its watchdog, link loss, and reopening: at once when an absent
// device appears, with backoff while a present one fails. Lives on the
// I/O thread; everything it writes is one whole command.
#include <chrono>
#include <cstdio>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "behave/io/asio.hpp"
#include "behave/io/device_watch.hpp"
#include "behave/io/robot_wire.hpp"
#include "behave/oi/commands.hpp"
#include "behave/oi/recording.hpp"
#include "behave/oi/sensor_stream.hpp"
#include "behave/result.hpp"
#include "behave/sensor_frame.hpp"

namespace behave::io {

struct LinkSettings {
  std::string device;
  unsigned baud = 115200;
  std::vector<std::uint8_t> stream_packets;
  int stream_copies = 2;  // each packet twice; one if the robot's copies differ
  bool set_latency_timer = true;
  std::chrono::milliseconds stream_timeout{100};
  int stream_retries = 3;
  std::chrono::milliseconds reconnect_max{5000};
  std::string trace_frames_path;  // if set: one oi::frame_digest line per frame taken
  // Sent between Start and the stream request when the daemon means to drive (Safe or Full),
  // so the robot is in its drive mode by the first frame; none when it does not.
  std::function<std::optional<oi::Bytes>()> mode_at_start;
  // Shared with the control thread, which writes its ticks' commands itself while the link
  // is not writing (robot_wire.hpp); none: every command goes through the link.
  RobotWire* wire = nullptr;
  // The descriptor as soon as it is open and configured, before any byte is written, and
  // -1 before it is closed: a fatal stop must reach a robot told Safe before its first
  // frame, and must never go to a closed (or reused) descriptor. None: nobody is told.
  std::function<void(int fd)> on_descriptor;
  // Sees every byte read (from_robot, as read) and every command the link writes (to_robot,
  // once written), for recordings; none: nothing is tapped.
  std::function<void(oi::RecordKind, std::span<const std::uint8_t>, TimePoint)> tap;
};

enum class LinkState { closed, opening, streaming, stalled };

struct LinkCounters {
  std::uint64_t reconnects = 0;
  std::uint64_t stream_requests = 0;
  std::uint64_t bytes_read = 0;
  std::uint64_t commands_written = 0;
  oi::StreamStats parser;
  oi::RejectionCounts rejected;    // checksum-valid frames the robot cannot have sent
  std::uint64_t hazard_stops = 0;  // stops written for a rejected frame claiming a hazard
  int stream_copies = 0;           // copies of each packet the stream now carries
};

class SerialLink {
 public:
  using FrameHandler = std::function<void(const SensorFrame&)>;
  using StateHandler = std::function<void(LinkState, const std::string& why)>;

  SerialLink(asio::io_context& io, LinkSettings settings, FrameHandler on_frame,
             StateHandler on_state);

  // Opens the device (or starts retrying if it is not there); an error if another process
  // holds it: one daemon per robot.
  Status start();
  // Queues one whole command; dropped while the port is closed.
  void send(oi::Bytes command);
  // Writes these at once, in one write(), blocking, bypassing the queue (shutdown and
  // fatal paths).
  void write_now(const std::vector<oi::Bytes>& commands);
  // The control thread's commands handed over up to `handed` are all queued by now: once
  // they are written it may write its own again.
  void flushed_when_written(std::uint64_t handed);
  void close();
  // Pulses BRC low through RTS to keep a Passive robot awake; false if the port cannot.
  bool pulse_brc();

  LinkState state() const { return state_; }
  const LinkCounters& counters() const { return counters_; }
  int native_handle();

 private:
  enum class Opened { yes, retrying, held };
  Opened open();
  void schedule_reopen(const std::string& why);
  void await_device(const std::string& why);
  void reopen_after(std::chrono::milliseconds delay);
  void reopen();
  void lost(const std::string& why);
  enum class Query { none, first };
  void request_stream(Query query);
  void send_one_copy();
  void trace(std::span<const std::uint8_t> payload);
  void read();
  struct Read {
    std::size_t bytes = 0;
    bool ended = false;  // end of file or an error: the link is lost
    int error = 0;       // errno, if an error
  };
  Read read_promised();
  void hold_until(std::size_t bytes);
  void take(std::span<const std::uint8_t> bytes);
  void write_next();
  void hold_wire();
  void release_wire();
  void arm_watchdog();
  void set_latency_timer();
  void set_state(LinkState state, const std::string& why);

  LinkSettings settings_;
  FrameHandler on_frame_;
  StateHandler on_state_;
  asio::serial_port port_;
  asio::steady_timer reopen_timer_;
  asio::steady_timer watchdog_;
  asio::steady_timer brc_timer_;
  DeviceWatch device_watch_;
  std::array<std::uint8_t, 1024> buffer_{};
  unsigned char vmin_ = 0;  // the tty's VMIN as last set; 0: not yet
  std::deque<oi::Bytes> writes_;
  bool writing_ = false;
  bool holding_wire_ = false;          // the control thread may not write
  std::uint64_t handed_queued_ = 0;    // what flushed_when_written last said
  std::vector<std::uint8_t> request_;  // the stream's list, second copies included
  oi::SensorStream stream_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> frame_trace_{nullptr, std::fclose};
  LinkState state_ = LinkState::closed;
  Clock::time_point last_frame_{};
  int retries_ = 0;
  bool first_open_ = true;  // the start-up query goes with it
  std::chrono::milliseconds backoff_{100};
  LinkCounters counters_;
  std::uint64_t generation_ = 0;      // bumps on every close: stale callbacks see a new value
  std::uint64_t reopen_attempt_ = 0;  // bumps on every reopen scheduled or begun
};

}  // namespace behave::io
