// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/api_server.hpp"

#include "behave/sensor_frame.hpp"

#include <grp.h>
#include <pwd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <deque>
#include <filesystem>
#include <vector>

#include "api_session.hpp"
#include "behave/io/log.hpp"

namespace behave::io {

std::string json_line(const nlohmann::json& message) {
  // Replace invalid UTF-8 rather than throw: a reply must always be sent.
  return message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}
namespace {

// The pid of a process that answers on the socket at `path`, or -1 (no file, or a stale one
// that refuses connections).
pid_t live_server_on(const std::string& path) {
  sockaddr_un address{};
  if (path.size() >= sizeof address.sun_path) return -1;
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  pid_t pid = -1;
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) {
    ucred cred{};
    socklen_t length = sizeof cred;
    pid = ::getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &cred, &length) == 0 ? cred.pid : 0;
  }
  ::close(fd);
  return pid;
}

}  // namespace

ApiServer::ApiServer(asio::io_context& io, ApiBackend& backend, ApiSettings settings)
    : backend_(backend),
      settings_(std::move(settings)),
      acceptor_(io),
      accept_retry_(io),
      watch_timer_(io) {}

ApiServer::~ApiServer() {
  close();
}

Status ApiServer::open() {
  std::error_code fs_ec;
  const auto parent = std::filesystem::path(settings_.path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, fs_ec)) {
    return Error{"api socket " + settings_.path + ": no directory " + parent.string()};
  }
  // A socket on which a daemon answers is never taken over: one daemon per robot.
  if (const pid_t other = live_server_on(settings_.path); other >= 0) {
    return Error{"api socket " + settings_.path + ": another behaved" +
                 (other > 0 ? " (pid " + std::to_string(other) + ")" : "") +
                 " is serving it; not replacing it"};
  }
  // Bound under a temporary name, given its mode and group, then renamed into place: no
  // client ever sees the socket with other permissions than the configured ones.
  const std::string staging = settings_.path + ".new";
  std::filesystem::remove(staging, fs_ec);
  boost::system::error_code ec;
  acceptor_.open(Local(), ec);
  if (!ec) acceptor_.bind(Local::endpoint(staging), ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) return Error{"api socket " + settings_.path + ": " + ec.message()};
  if (::chmod(staging.c_str(), settings_.mode) != 0) {
    return Error{"api socket " + settings_.path + ": chmod: " + std::strerror(errno)};
  }
  if (!settings_.group.empty()) {
    const group* g = ::getgrnam(settings_.group.c_str());
    if (!g) return Error{"api socket: no group '" + settings_.group + "'"};
    if (::chown(staging.c_str(), static_cast<uid_t>(-1), g->gr_gid) != 0) {
      return Error{"api socket " + settings_.path + ": chown to group " + settings_.group + ": " +
                   std::strerror(errno)};
    }
  }
  // Replaces a stale socket from an earlier run (nobody answered on it) in the same step.
  if (::rename(staging.c_str(), settings_.path.c_str()) != 0) {
    return Error{"api socket " + settings_.path + ": rename: " + std::strerror(errno)};
  }
  if (!settings_.control_group.empty()) {
    const group* g = ::getgrnam(settings_.control_group.c_str());
    if (!g) return Error{"api: no control group '" + settings_.control_group + "'"};
    control_gid_ = g->gr_gid;
    has_control_group_ = true;
  }
  accept();
  return {};
}

void ApiServer::close() {
  boost::system::error_code ignored;
  if (acceptor_.is_open()) {
    acceptor_.close(ignored);
    std::error_code fs_ec;
    std::filesystem::remove(settings_.path, fs_ec);
  }
  watch_timer_.cancel();
  auto sessions = sessions_;
  for (const auto& s : sessions)
    s->close();
}

void ApiServer::accept() {
  acceptor_.async_accept([this](const boost::system::error_code& ec, Local::socket socket) {
    if (ec == asio::error::operation_aborted || !acceptor_.is_open()) return;  // closed
    if (ec) return accept_later(ec);
    admit(std::move(socket));
    accept();
  });
}

// Out of descriptors or buffers: the error clears once clients go, so accepting pauses and
// resumes; it never stops for good.
void ApiServer::accept_later(const boost::system::error_code& ec) {
  ++counters_.accept_errors;
  if (const auto held = accept_error_log_.allow(0, LogLimiter::Clock::now()))
    spdlog::warn("api: accept failed: {}; retrying in 100 ms ({} more since the last line)",
                 ec.message(), *held);
  accept_retry_.expires_after(std::chrono::milliseconds(100));
  accept_retry_.async_wait([this](const boost::system::error_code& wait_ec) {
    if (!wait_ec && acceptor_.is_open()) accept();
  });
}

void ApiServer::admit(Local::socket socket) {
  const auto peer = peer_of(socket);
  const bool privileged = may_change(peer.uid, peer.gid);
  const auto total = static_cast<int>(sessions_.size());
  if (total >= settings_.max_clients) {
    ++counters_.refused_full;
    return turn_away(socket,
                     "too many clients (" + std::to_string(settings_.max_clients) + "); try later");
  }
  if (!privileged && (total >= settings_.max_clients - settings_.reserved_clients ||
                      sessions_by_uid_[peer.uid] >= settings_.max_clients_per_user)) {
    ++counters_.refused_per_user;
    if (const auto held = turned_away_log_.allow(peer.uid, LogLimiter::Clock::now()))
      spdlog::warn("api: turned away uid {}: at its connection cap ({} more since the last line)",
                   peer.uid, *held);
    return turn_away(socket, "too many clients from uid " + std::to_string(peer.uid) +
                                 " (or only reserved slots left); try later");
  }
  ++counters_.accepted;
  if (!privileged) ++sessions_by_uid_[peer.uid];
  auto session = std::make_shared<ApiSession>(*this, std::move(socket), peer, privileged);
  sessions_.insert(session);
  counters_.clients = sessions_.size();
  session->start();
}

void ApiServer::turn_away(Local::socket& socket, const std::string& why) {
  const auto busy = json_line(error_reply(why));
  boost::system::error_code ignored;
  socket.non_blocking(true, ignored);
  asio::write(socket, asio::buffer(busy), ignored);  // best effort; never waits
  socket.close(ignored);
}

void ApiServer::forget(ApiSession* session) {
  for (auto it = sessions_.begin(); it != sessions_.end(); ++it) {
    if (it->get() == session) {
      if (!session->privileged() && --sessions_by_uid_[session->uid()] <= 0)
        sessions_by_uid_.erase(session->uid());
      sessions_.erase(it);
      break;
    }
  }
  counters_.clients = sessions_.size();
}

namespace {

std::chrono::nanoseconds top_watch_period(const ApiSettings& s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(1.0 / s.max_watch_rate_hz));
}

}  // namespace

void ApiServer::watch_started() {
  if (watch_timer_running_) return;
  watch_timer_running_ = true;
  watch_timer_.expires_after(top_watch_period(settings_));
  watch_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) {
      watch_timer_running_ = false;
      return;
    }
    feed_watchers();
  });
}

void ApiServer::feed_watchers() {
  watchers_.clear();  // a send may drop a slow client and change the set: a copy is fed
  for (const auto& s : sessions_) {
    if (s->watching()) watchers_.push_back(s);
  }
  const auto now = WatchClock::now();
  const auto top = top_watch_period(settings_);
  for (const auto& s : watchers_)
    s->feed_watch(now, top);
  watch_timer_running_ = false;
  if (watchers_.empty()) return;
  watchers_.clear();
  watch_timer_running_ = true;
  // Fixed rate, not drifting; after a stall of the I/O thread, from now rather than in a
  // burst of catch-up wakes.
  watch_timer_.expires_at(std::max(watch_timer_.expiry() + top, now));
  watch_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) {
      watch_timer_running_ = false;
      return;
    }
    feed_watchers();
  });
}

void ApiServer::broadcast(const json& event) {
  auto sessions = sessions_;  // a send may drop a slow client and change the set
  for (const auto& s : sessions) {
    if (s->watching()) s->send(event);
  }
}

std::shared_ptr<const std::string> ApiServer::recording_line(
    std::span<const std::uint8_t> records) const {
  return std::make_shared<const std::string>(R"({"class":"REC","data":")" +
                                             oi::base64_encode(records) + "\"}\n");
}

std::vector<std::uint8_t> ApiServer::recording_header() {
  std::vector<std::uint8_t> out;
  oi::append_recording_header(out);
  auto meta = backend_.recording_meta();
  meta["source"] = "behaved";
  meta["release"] = BEHAVE_VERSION;
  oi::append_record(out, oi::RecordKind::meta, behave::Clock::now().time_since_epoch(),
                    meta.dump(-1, ' ', false, json::error_handler_t::replace));
  return out;
}

void ApiServer::send_recording(std::span<const std::uint8_t> records) {
  if (recorders_ == 0 || records.empty()) return;
  const auto line = recording_line(records);
  auto sessions = sessions_;  // a send may drop a slow client and change the set
  for (const auto& s : sessions) {
    if (s->recording()) s->send(line);
  }
}

// Root, the daemon's own user, or a member of the control group.
bool ApiServer::may_change(unsigned uid, unsigned gid) const {
  if (uid == 0 || uid == ::geteuid()) return true;
  if (!has_control_group_) return false;
  if (gid == control_gid_) return true;
  const passwd* pw = ::getpwuid(uid);
  if (!pw) return false;
  int count = 64;
  std::vector<gid_t> groups(static_cast<std::size_t>(count));
  if (::getgrouplist(pw->pw_name, pw->pw_gid, groups.data(), &count) < 0) return false;
  groups.resize(static_cast<std::size_t>(count));
  return std::find(groups.begin(), groups.end(), control_gid_) != groups.end();
}

}  // namespace behave::io
