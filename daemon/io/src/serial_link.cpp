// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/serial_link.hpp"

#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "behave/io/device_claim.hpp"
#include "behave/io/latency_timer.hpp"
#include "behave/io/log.hpp"
#include "behave/oi/frame_digest.hpp"
#include "behave/oi/opcodes.hpp"
#include "behave/oi/sensor_encode.hpp"

namespace behave::io {

SerialLink::SerialLink(asio::io_context& io, LinkSettings settings, FrameHandler on_frame,
                       StateHandler on_state)
    : settings_(std::move(settings)),
      on_frame_(std::move(on_frame)),
      on_state_(std::move(on_state)),
      port_(io),
      reopen_timer_(io),
      watchdog_(io),
      brc_timer_(io),
      device_watch_(io),
      request_(oi::stream_request(settings_.stream_packets, settings_.stream_copies)) {
  counters_.stream_copies = settings_.stream_copies;
  stream_.expect(request_);
  if (!settings_.trace_frames_path.empty()) {
    frame_trace_.reset(std::fopen(settings_.trace_frames_path.c_str(), "w"));
    if (!frame_trace_)
      spdlog::error("--trace-frames: cannot write {}: {}", settings_.trace_frames_path,
                    std::strerror(errno));
  }
}

// The whole frame as it came (header, N, payload, checksum), so that its digest can be
// looked up among the simulator's.
void SerialLink::trace(std::span<const std::uint8_t> payload) {
  oi::Bytes bytes{oi::stream_header, static_cast<std::uint8_t>(payload.size())};
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  bytes.push_back(oi::stream_checksum(bytes));
  std::fprintf(frame_trace_.get(), "%016llx\n",
               static_cast<unsigned long long>(oi::frame_digest(bytes)));
}

void SerialLink::set_state(LinkState state, const std::string& why) {
  if (state == state_) return;
  state_ = state;
  on_state_(state, why);
}

Status SerialLink::start() {
  if (open() == Opened::held) return Error{"cannot start: " + in_use_message(settings_.device)};
  return {};
}

SerialLink::Opened SerialLink::open() {
  set_state(LinkState::opening, "opening " + settings_.device);
  boost::system::error_code ec;
  port_.open(settings_.device, ec);
  if (ec == boost::system::errc::device_or_resource_busy) {  // TIOCEXCL: another one has it
    schedule_reopen(in_use_message(settings_.device));
    return Opened::held;
  }
  if (ec == boost::system::errc::no_such_file_or_directory) {
    await_device("cannot open " + settings_.device + ": " + ec.message());
    return Opened::retrying;
  }
  if (ec) {
    schedule_reopen("cannot open " + settings_.device + ": " + ec.message());
    return Opened::retrying;
  }
  if (const auto claimed = claim_device(port_.native_handle(), settings_.device); !claimed) {
    port_.close(ec);
    schedule_reopen(claimed.error());
    return Opened::held;
  }
  using base = asio::serial_port_base;
  port_.set_option(base::baud_rate(settings_.baud), ec);
  if (!ec) port_.set_option(base::character_size(8), ec);
  if (!ec) port_.set_option(base::parity(base::parity::none), ec);
  if (!ec) port_.set_option(base::stop_bits(base::stop_bits::one), ec);
  if (!ec) port_.set_option(base::flow_control(base::flow_control::none), ec);
  if (ec) {
    lost("cannot configure " + settings_.device + ": " + ec.message());
    return Opened::retrying;
  }
  if (settings_.on_descriptor) settings_.on_descriptor(port_.native_handle());
  if (settings_.set_latency_timer) set_latency_timer();
  if (settings_.wire) {
    hold_wire();
    settings_.wire->set_fd(port_.native_handle());
    release_wire();
  }
  vmin_ = 0;  // a new descriptor: VMIN is set again by the first read
  backoff_ = std::chrono::milliseconds(100);
  retries_ = 0;
  stream_.expect(request_);
  last_frame_ = Clock::now();
  // The start-up query goes with the first open only: a reopen follows a link lost or a
  // stream stalled, and a robot whose stream stalls may still answer a query; one fresh
  // frame a reopen would drive it on for a moment, again at every reopen.
  const Query query = std::exchange(first_open_, false) ? Query::first : Query::none;
  // What the robot sent before this open (an earlier daemon's stream) would be taken for
  // the reply.
  if (query == Query::first) ::tcflush(port_.native_handle(), TCIFLUSH);
  request_stream(query);
  read();
  arm_watchdog();
  return Opened::yes;
}

// Start puts the OI in Passive from any mode, Off included; then the drive mode, if the
// daemon means to drive, and the stream, so that the first frame can be driven on. The
// mode manager corrects the mode from there once frames agree on it. At open, a Query List
// of the stream's own list goes before the stream: the robot answers it at once, where the
// stream's first frame comes a period after the request (15 ms), so the first drive can be
// that much sooner.
void SerialLink::request_stream(Query query) {
  ++counters_.stream_requests;
  send(oi::encode_start());
  if (settings_.mode_at_start) {
    if (auto mode = settings_.mode_at_start()) send(std::move(*mode));
  }
  if (query == Query::first && stream_.await_reply()) send(oi::encode_query_list(request_));
  send(oi::encode_stream(request_));
}

// Firmware that samples a packet again for its second copy makes the copies differ in most
// frames, which no cable does with valid checksums: this robot is streamed one copy, and
// its frames are proven by the checksum, the ranges and plausibility alone.
void SerialLink::send_one_copy() {
  spdlog::warn(
      "robot.stream_copies: the robot's two copies of its packets differ in most "
      "frames; streaming one copy (frames are checked less strongly)");
  settings_.stream_copies = 1;
  counters_.stream_copies = 1;
  request_ = oi::stream_request(settings_.stream_packets, 1);
  stream_.expect(request_);
  send(oi::encode_stream(request_));
}

void SerialLink::schedule_reopen(const std::string& why) {
  set_state(LinkState::closed, why);
  ++counters_.reconnects;
  reopen_after(backoff_);
  backoff_ = std::min(backoff_ * 2, settings_.reconnect_max);
}

// One pending reopen at a time: a timer or watch that fires after another attempt began
// finds a newer attempt number and does nothing.
void SerialLink::reopen_after(std::chrono::milliseconds delay) {
  reopen_timer_.expires_after(delay);
  reopen_timer_.async_wait(
      [this, attempt = ++reopen_attempt_](const boost::system::error_code& ec) {
        if (!ec && attempt == reopen_attempt_) reopen();
      });
}

void SerialLink::reopen() {
  ++reopen_attempt_;
  device_watch_.cancel();
  reopen_timer_.cancel();
  static_cast<void>(open());
}

// An absent device is waited for, not polled with a growing backoff: it is opened as soon as
// it appears, however long it was away. The poll at the backoff's ceiling only covers an
// event inotify cannot give (a full queue, a watch limit reached).
void SerialLink::await_device(const std::string& why) {
  set_state(LinkState::closed, why);
  ++counters_.reconnects;
  reopen_after(settings_.reconnect_max);
  const bool watching = device_watch_.arm(settings_.device, [this, attempt = reopen_attempt_] {
    if (attempt == reopen_attempt_) reopen();
  });
  if (watching) return;
  reopen_after(backoff_);  // no inotify: poll with the backoff, as for a failing device
  backoff_ = std::min(backoff_ * 2, settings_.reconnect_max);
}

void SerialLink::lost(const std::string& why) {
  close();
  schedule_reopen(why);
}

void SerialLink::close() {
  ++generation_;
  ++reopen_attempt_;
  device_watch_.cancel();
  reopen_timer_.cancel();
  boost::system::error_code ignored;
  watchdog_.cancel();
  brc_timer_.cancel();
  hold_wire();  // the control thread never writes to a closed (or reused) descriptor
  if (settings_.wire) settings_.wire->set_fd(-1);
  if (port_.is_open()) {
    if (settings_.on_descriptor) settings_.on_descriptor(-1);
    release_device(port_.native_handle());
    port_.close(ignored);
  }
  writes_.clear();
  writing_ = false;
  release_wire();
}

// While the link writes, the wire is its own: the control thread hands its commands over.
void SerialLink::hold_wire() {
  if (!settings_.wire || holding_wire_) return;
  settings_.wire->lock();
  holding_wire_ = true;
}

// Nothing left to write: what was handed over is out (or was dropped with the port).
void SerialLink::release_wire() {
  if (!settings_.wire || !holding_wire_) return;
  settings_.wire->flushed(handed_queued_);
  holding_wire_ = false;
  settings_.wire->unlock();
}

void SerialLink::flushed_when_written(std::uint64_t handed) {
  handed_queued_ = handed;
  if (settings_.wire && !holding_wire_) settings_.wire->flushed(handed);
}

// One wake per frame: the tty holds the reader back (VMIN) until the bytes that can complete
// the frame begun are there, and the wait is for readiness alone; then those bytes are read
// with no wait between (read_promised), and never a read that finds nothing (EAGAIN).
void SerialLink::read() {
  hold_until(stream_.bytes_to_complete());
  port_.async_read_some(
      asio::null_buffers(),
      [this, generation = generation_](const boost::system::error_code& ec, std::size_t) {
        if (generation != generation_) return;
        if (ec) {
          lost("link lost: " + ec.message());
          return;
        }
        const Read got = read_promised();
        if (got.bytes > 0) take(std::span(buffer_.data(), got.bytes));
        if (generation != generation_) return;  // what was taken closed the port
        if (got.ended) {
          lost(got.error == 0 ? std::string("link lost: end of file")
                              : "link lost: " + std::string(std::strerror(got.error)));
          return;
        }
        read();
      });
}

// Linux's tty layer hands one read() at most 64 bytes while VMIN is over 64 (the n_tty
// read continues past its 64-byte chunk only once VMIN bytes are copied), so a frame of 135
// comes in three reads. Readiness promised VMIN bytes (one on what is not a tty): they are
// read back to back, and no read is made past them.
SerialLink::Read SerialLink::read_promised() {
  const std::size_t promised = vmin_ > 0 ? vmin_ : 1;
  Read got;
  while (got.bytes < promised && got.bytes < buffer_.size()) {
    const auto n =
        ::read(port_.native_handle(), buffer_.data() + got.bytes, buffer_.size() - got.bytes);
    if (n > 0) {
      got.bytes += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) break;  // fewer than promised after all: wait again
    got.ended = true;
    got.error = n == 0 ? 0 : errno;
    break;
  }
  return got;
}

// Sets the tty's VMIN to `bytes` (at most 255, what a cc_t holds) when it changes. Not a tty
// (a test's socket): the reader just wakes more often.
void SerialLink::hold_until(std::size_t bytes) {
  const auto vmin = static_cast<cc_t>(std::clamp<std::size_t>(bytes, 1, 255));
  if (vmin == vmin_) return;
  termios tio{};
  const int fd = port_.native_handle();
  if (::tcgetattr(fd, &tio) != 0) return;
  tio.c_cc[VMIN] = vmin;
  tio.c_cc[VTIME] = 0;  // with VTIME set, poll would report every byte again
  if (::tcsetattr(fd, TCSANOW, &tio) == 0) vmin_ = vmin;
}

void SerialLink::take(std::span<const std::uint8_t> bytes) {
  counters_.bytes_read += bytes.size();
  const auto arrived = Clock::now();
  if (settings_.tap) settings_.tap(oi::RecordKind::from_robot, bytes, arrived);
  const auto fed = stream_.feed(bytes, arrived, [this](const SensorFrame& f) {
    if (frame_trace_) trace(stream_.handed_on());
    on_frame_(f);
  });
  // An unproven frame may not move the robot, but one that claims a hazard stops it at
  // once: stopping never waits for proof.
  if (fed.hazard_claims > 0) {
    counters_.hazard_stops += fed.hazard_claims;
    send(oi::encode_drive_direct(DriveCommand::stop()));
  }
  counters_.rejected = stream_.rejected();
  if (fed.copies_resampled) send_one_copy();
  if (fed.reply_rejected)
    spdlog::info(
        "the reply to the start-up query (149) was not a proven frame (bytes lost, or sent "
        "before it); the first stream frame is waited for instead");
  if (fed.frames > 0) {
    last_frame_ = arrived;
    retries_ = 0;
    set_state(LinkState::streaming, "streaming");
  }
  counters_.parser = stream_.stats();
}

void SerialLink::arm_watchdog() {
  watchdog_.expires_after(settings_.stream_timeout);
  watchdog_.async_wait([this, generation = generation_](const boost::system::error_code& ec) {
    if (ec || generation != generation_) return;
    if (Clock::now() - last_frame_ >= settings_.stream_timeout) {
      set_state(LinkState::stalled,
                "no stream frame for " + std::to_string(settings_.stream_timeout.count()) + " ms");
      if (++retries_ > settings_.stream_retries) {
        lost("the stream did not resume after " + std::to_string(settings_.stream_retries) +
             " requests");
        return;
      }
      // A robot reset (Off, no stream) needs Start and the stream again.
      request_stream(Query::none);
    }
    arm_watchdog();
  });
}

void SerialLink::send(oi::Bytes command) {
  if (!port_.is_open()) return;
  writes_.push_back(std::move(command));
  if (!writing_) write_next();
}

void SerialLink::write_next() {
  if (writes_.empty()) {
    writing_ = false;
    release_wire();
    return;
  }
  writing_ = true;
  hold_wire();
  asio::async_write(
      port_, asio::buffer(writes_.front()),
      [this, generation = generation_](const boost::system::error_code& ec, std::size_t) {
        if (generation != generation_) return;
        if (ec) {
          lost("write failed: " + ec.message());
          return;
        }
        ++counters_.commands_written;
        if (settings_.tap) settings_.tap(oi::RecordKind::to_robot, writes_.front(), Clock::now());
        writes_.pop_front();
        write_next();
      });
}

void SerialLink::write_now(const std::vector<oi::Bytes>& commands) {
  if (!port_.is_open()) return;
  const bool held = holding_wire_;
  hold_wire();
  // One write() for the lot: the stop thread writes zero drives to the same descriptor,
  // and a tty never splits one write for another writer's, so none lands inside the
  // sequence (it did between Start and Stop, and a reader of the wire saw no sequence).
  oi::Bytes all;
  for (const auto& c : commands)
    all.insert(all.end(), c.begin(), c.end());
  boost::system::error_code ec;
  asio::write(port_, asio::buffer(all), ec);
  if (!ec && settings_.tap) {
    for (const auto& c : commands)
      settings_.tap(oi::RecordKind::to_robot, c, Clock::now());
  }
  if (!held) release_wire();
}

int SerialLink::native_handle() {
  return port_.is_open() ? port_.native_handle() : -1;
}

bool SerialLink::pulse_brc() {
  const int fd = native_handle();
  int rts = TIOCM_RTS;
  if (fd < 0 || ::ioctl(fd, TIOCMBIS, &rts) != 0) return false;  // RTS asserted = BRC low
  brc_timer_.expires_after(std::chrono::seconds(1));
  brc_timer_.async_wait([this](const boost::system::error_code& ec) {
    int line = TIOCM_RTS;
    if (!ec && native_handle() >= 0) ::ioctl(native_handle(), TIOCMBIC, &line);
  });
  return true;
}

void SerialLink::set_latency_timer() {
  const auto timer = set_latency_timer_1ms(settings_.device);
  if (timer.outcome == LatencyTimer::absent)
    spdlog::debug("{} has no FTDI latency timer ({}); leaving it", settings_.device,
                  timer.file.string());
  if (timer.outcome == LatencyTimer::not_writable)
    spdlog::warn(
        "cannot set {} to 1 ms (it is {} ms; the udev rule in systemd/ sets it): the "
        "stream may arrive in bursts",
        timer.file.string(), timer.was_ms);
}

}  // namespace behave::io
