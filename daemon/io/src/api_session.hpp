// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// One client of the socket API (api/PROTOCOL.md): reads request lines, answers each in order
// (a change once it took effect), streams STATUS to a watcher, and closes a client that does
// not read. Private to api_server.cpp.
#include <sys/socket.h>

#include <algorithm>
#include <deque>
#include <memory>
#include <string>

#include "behave/io/api_server.hpp"
#include "behave/io/log.hpp"
#include "behave/oi/recording.hpp"

namespace behave::io {

using nlohmann::json;
using Local = asio::local::stream_protocol;

namespace {

inline json error_reply(const std::string& message, const std::string& id = {}) {
  json reply{{"class", "ERROR"}, {"message", message}};
  if (!id.empty()) reply["id"] = id;
  return reply;
}

struct Peer {
  unsigned uid = 65534, gid = 65534;  // nobody, if the kernel will not say
};

inline Peer peer_of(Local::socket& socket) {
  Peer peer;
  ucred cred{};
  socklen_t length = sizeof cred;
  if (::getsockopt(socket.native_handle(), SOL_SOCKET, SO_PEERCRED, &cred, &length) == 0) {
    peer.uid = cred.uid;
    peer.gid = cred.gid;
  }
  return peer;
}

// A shared STATUS line with this request's id added: the line's closing brace reopened.
inline std::shared_ptr<const std::string> line_with_id(std::shared_ptr<const std::string> line,
                                                       const std::string& id) {
  if (id.empty() || line->size() < 2) return line;
  std::string text(*line, 0, line->size() - 2);  // without "}\n"
  text += ",\"id\":";
  text += json(id).dump(-1, ' ', false, json::error_handler_t::replace);
  text += "}\n";
  return std::make_shared<const std::string>(std::move(text));
}

}  // namespace

using WatchClock = asio::steady_timer::clock_type;

class ApiSession : public std::enable_shared_from_this<ApiSession> {
 public:
  ApiSession(ApiServer& server, Local::socket socket, Peer peer, bool privileged)
      : server_(server),
        socket_(std::move(socket)),
        input_(server.settings_.max_line_bytes + 1),
        idle_timer_(socket_.get_executor()),
        uid_(peer.uid),
        gid_(peer.gid),
        privileged_(privileged) {}

  void start() {
    send(json{{"class", "VERSION"},
              {"release", BEHAVE_VERSION},
              {"proto_major", core::protocol_major},
              {"proto_minor", core::protocol_minor}});
    arm_idle_timer(server_.settings_.idle_timeout);
    read();
  }

  unsigned uid() const { return uid_; }
  bool privileged() const { return privileged_; }

  void send(const json& message) { send(std::make_shared<const std::string>(json_line(message))); }

  // A line shared with other sessions (STATUS): queued without a copy.
  void send(std::shared_ptr<const std::string> text) {
    if (closed_) return;
    queued_bytes_ += text->size();
    if (queued_bytes_ > server_.settings_.max_queued_bytes) {
      ++server_.counters_.dropped_slow;
      spdlog::warn("api: dropping client uid {}: it is not reading ({} bytes queued)", uid_,
                   queued_bytes_);
      close();
      return;
    }
    writes_.push_back(std::move(text));
    if (writes_.size() == 1) write_next();
  }

  bool watching() const { return watching_; }
  bool recording() const { return recording_; }
  // The server's watch timer, at the top rate: a STATUS if this watcher's turn has come
  // (within half the top period, so a watcher at the top rate gets every one).
  void feed_watch(WatchClock::time_point now, std::chrono::nanoseconds top_period) {
    if (!watching_ || closed_ || now + top_period / 2 < next_watch_at_) return;
    send(server_.backend_.status_line());
    next_watch_at_ += period_;
    if (next_watch_at_ + top_period < now) next_watch_at_ = now + period_;  // fell behind
  }

  void close() {
    if (closed_) return;
    closed_ = true;
    stop_recording();
    boost::system::error_code ignored;
    idle_timer_.cancel();
    socket_.close(ignored);
    server_.forget(this);
  }

 private:
  void read() {
    reading_ = true;
    last_line_at_ = asio::steady_timer::clock_type::now();
    asio::async_read_until(socket_, input_, '\n',
                           [self = shared_from_this()](const boost::system::error_code& ec,
                                                       std::size_t n) { self->on_line(ec, n); });
  }

  // A silent client holding no watch only takes a slot: closed after idle_timeout. One timer
  // for the session's life, not one per request: when it fires it looks at how long the
  // client has been silent and waits out the rest.
  void arm_idle_timer(std::chrono::nanoseconds after) {
    const auto idle = server_.settings_.idle_timeout;
    if (idle.count() <= 0) return;
    idle_timer_.expires_after(after);
    idle_timer_.async_wait([weak = weak_from_this(), idle](const boost::system::error_code& ec) {
      auto self = weak.lock();
      if (ec || !self || self->closed_) return;
      const auto silent = asio::steady_timer::clock_type::now() - self->last_line_at_;
      if (self->watching_ || self->recording_ || !self->reading_) return self->arm_idle_timer(idle);
      if (silent < idle) return self->arm_idle_timer(idle - silent);
      ++self->server_.counters_.closed_idle;
      self->send(error_reply("idle for " +
                             std::to_string(self->server_.settings_.idle_timeout.count() / 1000) +
                             " s with no watch; closing"));
      self->shutdown_after_writes_ = true;
      if (self->writes_.empty()) self->close();
    });
  }

  void on_line(const boost::system::error_code& ec, std::size_t n) {
    if (closed_) return;
    reading_ = false;
    if (ec == asio::error::not_found) {  // the buffer filled without a newline
      ++server_.counters_.errors;
      send(error_reply("request line longer than " +
                       std::to_string(server_.settings_.max_line_bytes) + " bytes; closing"));
      shutdown_after_writes_ = true;
      if (writes_.empty()) close();
      return;
    }
    if (ec) {
      close();
      return;
    }
    std::string line(asio::buffers_begin(input_.data()),
                     asio::buffers_begin(input_.data()) + static_cast<long>(n));
    input_.consume(n);
    line.pop_back();
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // A change is answered once it took effect; the next line waits for that answer, so
    // replies come in request order.
    if (!line.empty() && !handle(line)) return;
    if (!closed_) read();
  }

  // False while a change is under way (reading resumes when it is answered).
  bool handle(const std::string& line) {
    ++server_.counters_.requests;
    if (line == R"({"class":"status"})") {  // the commonest request, matched as bytes
      send(server_.backend_.status_line());
      return true;
    }
    auto request = core::parse_api_request(line);
    if (!request) {
      ++server_.counters_.errors;
      send(error_reply(request.error(), core::request_id(line)));
      return true;
    }
    if (request->changes() && !server_.may_change(uid_, gid_)) {
      ++server_.counters_.denied;
      if (const auto held = server_.denial_log_.allow(uid_, LogLimiter::Clock::now()))
        spdlog::warn(
            "api: refused '{}' from uid {}: not root, the daemon's user or in the control group "
            "({} more refusals since the last line)",
            core::name(request->kind), uid_, *held);
      send(
          error_reply("permission denied: uid " + std::to_string(uid_) + " may read but not change",
                      request->id));
      return true;
    }
    if (request->changes()) {
      change(*request);
      return false;
    }
    if (request->kind == core::ApiRequest::Kind::status) {
      send(line_with_id(server_.backend_.status_line(), request->id));
    } else {
      send(answer(*request));
      send_header_if_due();
    }
    return true;
  }

  json answer(const core::ApiRequest& r) {
    using Kind = core::ApiRequest::Kind;
    auto& backend = server_.backend_;
    if (r.kind == Kind::watch) return watch(r);
    if (r.kind == Kind::record) return record(r);
    return with_id(backend.stats(), r.id);
  }

  void change(const core::ApiRequest& r) {
    server_.backend_.change(
        r, [weak = weak_from_this(), kind = r.kind, id = r.id](ChangeResult result) {
          auto self = weak.lock();
          if (!self || self->closed_) return;
          if (!result.refused.empty()) {
            ++self->server_.counters_.errors;
            self->send(error_reply(std::string(core::name(kind)) + ": " + result.refused, id));
          } else {
            json ok{{"class", "OK"}, {"request", std::string(core::name(kind))}};
            ok.update(result.state);
            self->send(with_id(std::move(ok), id));
          }
          if (!self->closed_) self->read();
        });
  }

  static json with_id(json reply, const std::string& id) {
    if (!id.empty()) reply["id"] = id;
    return reply;
  }

  json watch(const core::ApiRequest& r) {
    watching_ = r.watch_on;
    // Clamped both ways: a tiny rate would overflow the timer's period.
    const double rate =
        std::clamp(r.rate_hz, core::min_watch_rate_hz, server_.settings_.max_watch_rate_hz);
    if (watching_) {
      period_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
          std::chrono::duration<double>(1.0 / rate));
      next_watch_at_ = WatchClock::now() + period_;
      server_.watch_started();
    }
    return with_id(
        json{{"class", "WATCH"}, {"enable", watching_}, {"rate_hz", watching_ ? rate : 0.0}}, r.id);
  }

  // The reply, then this session's own file header and meta record; the records follow as
  // REC lines, each holding whole records, so a client that appends them has a recording
  // that ends on a record boundary whenever it stops.
  json record(const core::ApiRequest& r) {
    if (r.record_on && !recording_) {
      recording_ = true;
      ++server_.recorders_;
      pending_header_ = true;
    } else if (!r.record_on) {
      stop_recording();
    }
    return with_id(
        json{{"class", "RECORD"}, {"enable", recording_}, {"format", oi::recording_version}}, r.id);
  }
  void stop_recording() {
    if (!recording_) return;
    recording_ = false;
    --server_.recorders_;
  }

 public:
  // After the RECORD reply: the header and meta record go first, once.
  void send_header_if_due() {
    if (!pending_header_ || closed_) return;
    pending_header_ = false;
    send(server_.recording_line(server_.recording_header()));
  }

 private:
  void write_next() {
    asio::async_write(
        socket_, asio::buffer(*writes_.front()),
        [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
          if (self->closed_) return;
          if (ec) {
            self->close();
            return;
          }
          self->queued_bytes_ -= n;
          self->writes_.pop_front();
          if (!self->writes_.empty()) {
            self->write_next();
          } else if (self->shutdown_after_writes_) {
            self->close();
          }
        });
  }

  ApiServer& server_;
  Local::socket socket_;
  asio::streambuf input_;
  asio::steady_timer idle_timer_;
  std::deque<std::shared_ptr<const std::string>> writes_;
  std::size_t queued_bytes_ = 0;
  std::chrono::nanoseconds period_{0};
  WatchClock::time_point next_watch_at_{};
  unsigned uid_ = 65534, gid_ = 65534;
  bool privileged_ = false;
  bool watching_ = false;
  bool recording_ = false;
  bool pending_header_ = false;
  bool closed_ = false;
  bool shutdown_after_writes_ = false;
  bool reading_ = false;  // waiting for the client's next line (not for a change's answer)
  asio::steady_timer::clock_type::time_point last_line_at_{};
};

}  // namespace behave::io
