#include "behave/io/api_server.hpp"

#include <grp.h>
#include <pwd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <deque>
#include <filesystem>
#include <vector>

#include "behave/io/log.hpp"

namespace behave::io {

using nlohmann::json;
using Local = asio::local::stream_protocol;

namespace {

json error_reply(const std::string& message, const std::string& id = {}) {
  json reply{{"class", "ERROR"}, {"message", message}};
  if (!id.empty()) reply["id"] = id;
  return reply;
}

std::string line_of(const json& j) {
  // Replace invalid UTF-8 rather than throw: a reply must always be sent.
  return j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace

class ApiSession : public std::enable_shared_from_this<ApiSession> {
 public:
  ApiSession(ApiServer& server, Local::socket socket)
      : server_(server),
        socket_(std::move(socket)),
        input_(server.settings_.max_line_bytes + 1),
        watch_timer_(socket_.get_executor()) {
    ucred cred{};
    socklen_t length = sizeof cred;
    if (::getsockopt(socket_.native_handle(), SOL_SOCKET, SO_PEERCRED, &cred, &length) == 0) {
      uid_ = cred.uid;
      gid_ = cred.gid;
    }
  }

  void start() {
    send(json{{"class", "VERSION"},
              {"release", BEHAVE_VERSION},
              {"proto_major", core::protocol_major},
              {"proto_minor", core::protocol_minor}});
    read();
  }

  void send(const json& message) {
    if (closed_) return;
    auto text = line_of(message);
    queued_bytes_ += text.size();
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
  void close() {
    if (closed_) return;
    closed_ = true;
    boost::system::error_code ignored;
    watch_timer_.cancel();
    socket_.close(ignored);
    server_.forget(this);
  }

 private:
  void read() {
    asio::async_read_until(socket_, input_, '\n',
                           [self = shared_from_this()](const boost::system::error_code& ec,
                                                       std::size_t n) { self->on_line(ec, n); });
  }

  void on_line(const boost::system::error_code& ec, std::size_t n) {
    if (closed_) return;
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
    auto request = core::parse_api_request(line);
    if (!request) {
      ++server_.counters_.errors;
      send(error_reply(request.error()));
      return true;
    }
    if (request->changes() && !server_.may_change(uid_, gid_)) {
      ++server_.counters_.denied;
      spdlog::warn(
          "api: refused '{}' from uid {}: not root, the daemon's user or in the control group",
          core::name(request->kind), uid_);
      send(
          error_reply("permission denied: uid " + std::to_string(uid_) + " may read but not change",
                      request->id));
      return true;
    }
    if (request->changes()) {
      change(*request);
      return false;
    }
    send(answer(*request));
    return true;
  }

  json answer(const core::ApiRequest& r) {
    using Kind = core::ApiRequest::Kind;
    auto& backend = server_.backend_;
    if (r.kind == Kind::watch) return watch(r);
    return with_id(r.kind == Kind::stats ? backend.stats() : backend.status(), r.id);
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
    watch_timer_.cancel();
    const double rate = std::min(r.rate_hz, server_.settings_.max_watch_rate_hz);
    if (watching_) {
      period_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
          std::chrono::duration<double>(1.0 / rate));
      tick_watch();
    }
    return with_id(
        json{{"class", "WATCH"}, {"enable", watching_}, {"rate_hz", watching_ ? rate : 0.0}}, r.id);
  }

  void tick_watch() {
    watch_timer_.expires_after(period_);
    watch_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      if (ec || self->closed_ || !self->watching_) return;
      self->send(self->server_.backend_.status());
      self->tick_watch();
    });
  }

  void write_next() {
    asio::async_write(
        socket_, asio::buffer(writes_.front()),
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
  asio::steady_timer watch_timer_;
  std::deque<std::string> writes_;
  std::size_t queued_bytes_ = 0;
  std::chrono::nanoseconds period_{0};
  unsigned uid_ = 65534, gid_ = 65534;
  bool watching_ = false;
  bool closed_ = false;
  bool shutdown_after_writes_ = false;
};

ApiServer::ApiServer(asio::io_context& io, ApiBackend& backend, ApiSettings settings)
    : backend_(backend), settings_(std::move(settings)), acceptor_(io) {}

ApiServer::~ApiServer() {
  close();
}

Status ApiServer::open() {
  std::error_code fs_ec;
  const auto parent = std::filesystem::path(settings_.path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, fs_ec)) {
    return Error{"api socket " + settings_.path + ": no directory " + parent.string()};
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
  // Replaces a stale socket from an earlier run in the same step.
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
  auto sessions = sessions_;
  for (const auto& s : sessions)
    s->close();
}

void ApiServer::accept() {
  acceptor_.async_accept([this](const boost::system::error_code& ec, Local::socket socket) {
    if (ec) return;  // closed
    if (sessions_.size() >= static_cast<std::size_t>(settings_.max_clients)) {
      ++counters_.refused_full;
      const auto busy = line_of(error_reply(
          "too many clients (" + std::to_string(settings_.max_clients) + "); try later"));
      boost::system::error_code ignored;
      socket.non_blocking(true, ignored);
      asio::write(socket, asio::buffer(busy), ignored);  // best effort; never waits
      socket.close(ignored);
    } else {
      ++counters_.accepted;
      auto session = std::make_shared<ApiSession>(*this, std::move(socket));
      sessions_.insert(session);
      counters_.clients = sessions_.size();
      session->start();
    }
    accept();
  });
}

void ApiServer::forget(ApiSession* session) {
  for (auto it = sessions_.begin(); it != sessions_.end(); ++it) {
    if (it->get() == session) {
      sessions_.erase(it);
      break;
    }
  }
  counters_.clients = sessions_.size();
}

void ApiServer::broadcast(const json& event) {
  auto sessions = sessions_;  // a send may drop a slow client and change the set
  for (const auto& s : sessions) {
    if (s->watching()) s->send(event);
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
