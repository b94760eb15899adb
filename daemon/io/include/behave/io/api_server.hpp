// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The local socket API (api/PROTOCOL.md): newline-delimited JSON on a Unix stream socket,
// served on the I/O thread from snapshots. Bounded lines and clients; a watcher that does
// not read is dropped, never waited for; changes only from permitted peers (SO_PEERCRED).
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "behave/core/api_request.hpp"
#include "behave/drive_command.hpp"
#include "behave/io/asio.hpp"
#include "behave/io/log_limiter.hpp"

namespace behave::io {

struct ApiSettings {
  std::string path;
  unsigned mode = 0660;
  std::string group;          // owner group of the socket file ("" = the daemon's)
  std::string control_group;  // its members may change things
  int max_clients = 64;
  // An unprivileged peer (not root, the daemon's user or the control group) may hold at most
  // max_clients_per_user connections, and never the last reserved_clients slots, so that
  // no local user can lock the operators out.
  int max_clients_per_user = 8;
  int reserved_clients = 8;
  // A client that sends nothing and watches nothing for this long is closed (0: never).
  std::chrono::milliseconds idle_timeout{std::chrono::seconds(30)};
  std::size_t max_line_bytes = 4096;
  std::size_t max_queued_bytes = 256 * 1024;  // a client further behind than this is dropped
  double max_watch_rate_hz = 66.7;            // the tick rate
};

struct ApiCounters {
  std::uint64_t accepted = 0;
  std::uint64_t refused_full = 0;
  std::uint64_t requests = 0;
  std::uint64_t errors = 0;
  std::uint64_t denied = 0;
  std::uint64_t dropped_slow = 0;
  std::uint64_t refused_per_user = 0;  // an unprivileged peer at its cap or at the reserve
  std::uint64_t closed_idle = 0;
  std::uint64_t accept_errors = 0;  // EMFILE, ENFILE, ENOBUFS...: accepting resumes after a pause
  std::uint64_t clients = 0;
};

// The answer to a change: refused (and why), or done with the state that resulted, which
// the OK reply carries.
struct ChangeResult {
  std::string refused;
  nlohmann::json state = nlohmann::json::object();
};
using ChangeDone = std::function<void(ChangeResult)>;

// One reply or event as sent: compact JSON and a newline, invalid UTF-8 replaced.
std::string json_line(const nlohmann::json& message);

// What the server asks of the daemon.
class ApiBackend {
 public:
  virtual ~ApiBackend() = default;
  virtual nlohmann::json status() = 0;
  // STATUS as sent. A backend may build it once per snapshot and share it among every
  // reply and watcher; this one builds it each time.
  virtual std::shared_ptr<const std::string> status_line() {
    return std::make_shared<const std::string>(json_line(status()));
  }
  virtual nlohmann::json stats() = 0;
  // mode, enable, disable, drive, reload: `done` is called once, on the I/O thread, after
  // the change took effect or was refused; a status asked for after it shows the change.
  virtual void change(const core::ApiRequest& request, ChangeDone done) = 0;
  // What a recording's meta record says (docs/recording.md): who recorded, the link.
  virtual nlohmann::json recording_meta() { return nlohmann::json::object(); }
};

class ApiSession;

class ApiServer {
 public:
  ApiServer(asio::io_context& io, ApiBackend& backend, ApiSettings settings);
  ~ApiServer();

  // Creates the socket file with its mode and group; errors say what failed.
  Status open();
  void close();
  void broadcast(const nlohmann::json& event);  // to every watching client
  // Whole records (oi/recording.hpp), to every recording client as one REC line.
  void send_recording(std::span<const std::uint8_t> records);
  int recorders() const { return recorders_; }

  const ApiCounters& counters() const { return counters_; }
  const ApiSettings& settings() const { return settings_; }

 private:
  friend class ApiSession;
  void accept();
  void accept_later(const boost::system::error_code& ec);
  void admit(asio::local::stream_protocol::socket socket);
  void turn_away(asio::local::stream_protocol::socket& socket, const std::string& why);
  bool may_change(unsigned uid, unsigned gid) const;
  void forget(ApiSession* session);
  // One timer at the top watch rate feeds every watcher, rather than a timer each: 64
  // watchers cost about one timer's wakes. It runs while anyone watches.
  void watch_started();
  void feed_watchers();
  // A recording's header and meta record, for a client that starts recording.
  std::vector<std::uint8_t> recording_header();
  std::shared_ptr<const std::string> recording_line(std::span<const std::uint8_t> records) const;

  ApiBackend& backend_;
  ApiSettings settings_;
  asio::local::stream_protocol::acceptor acceptor_;
  asio::steady_timer accept_retry_;
  asio::steady_timer watch_timer_;
  bool watch_timer_running_ = false;
  std::vector<std::shared_ptr<ApiSession>> watchers_;  // one feed's, reused
  std::set<std::shared_ptr<ApiSession>> sessions_;
  std::map<unsigned, int> sessions_by_uid_;               // unprivileged peers only
  LogLimiter turned_away_log_{std::chrono::seconds(10)};  // by uid: connections refused
  LogLimiter denial_log_{std::chrono::seconds(10)};       // by uid: changes refused
  LogLimiter accept_error_log_{std::chrono::seconds(10)};
  ApiCounters counters_;
  int recorders_ = 0;  // sessions recording
  unsigned control_gid_ = 0;
  bool has_control_group_ = false;
};

}  // namespace behave::io
