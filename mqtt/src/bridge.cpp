// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "bridge.hpp"

#include <poll.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "behave/socket_path.hpp"

namespace behave::mqtt {
namespace {

constexpr auto command_timeout = std::chrono::seconds(5);
constexpr auto keep_alive_every = std::chrono::seconds(1);
constexpr std::string_view request_id_prefix = "mqtt-";

}  // namespace

void Bridge::Backoff::failed(Clock::time_point now) {
  next = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(now_s));
  now_s = std::min(max_s, now_s * 2.0);
}

Bridge::Bridge(BridgeConfig config, std::string version)
    : config_(std::move(config)),
      version_(std::move(version)),
      socket_path_(config_.socket.empty() ? default_socket_path_to_connect() : config_.socket),
      topics_(config_.prefix, config_.robot),
      broker_(config_.broker, topics_.availability(),
              {[this] { on_broker_up(); }, [this](std::string why) { refused_ = std::move(why); },
               [this](std::string topic, std::string payload) {
                 if (topic == topics_.command()) on_command(payload);
               }}),
      behaved_backoff_{0.2, config_.behaved_reconnect_max_s, 0.2},
      broker_backoff_{config_.broker.reconnect_min_s, config_.broker.reconnect_max_s,
                      config_.broker.reconnect_min_s} {}

void Bridge::log(const std::string& line) {
  std::fprintf(stderr, "behave-mqtt: %s\n", line.c_str());
  std::fflush(stderr);
}

void Bridge::try_behaved(Clock::time_point now) {
  if (behaved_.connected() || now < behaved_backoff_.next) return;
  // Searched again each time: behaved may make its socket after the bridge started.
  if (config_.socket.empty()) socket_path_ = default_socket_path_to_connect();
  if (const auto error = behaved_.open(socket_path_, config_.rate_hz)) {
    if (*error != behaved_error_) log(*error + "; retrying");
    behaved_error_ = *error;
    behaved_backoff_.failed(now);
    return;
  }
  behaved_error_.clear();
  behaved_backoff_.succeeded();
  log("watching behaved on " + socket_path_);
}

void Bridge::behaved_lost(const std::string& why, Clock::time_point now) {
  log("lost behaved (" + why + "); retrying");
  behaved_.close();
  behaved_error_ = "lost behaved (" + why + ")";
  behaved_backoff_.failed(now);
  for (const auto& [n, p] : pending_)
    broker_.publish(topics_.result(), command_refusal(p.id, p.command, "behaved went away: " + why),
                    false);
  pending_.clear();
  status_ = nlohmann::json();
  publish_availability();
}

void Bridge::try_broker(Clock::time_point now) {
  if (broker_.open() || now < broker_backoff_.next) return;
  refused_.clear();
  if (const auto error = broker_.connect()) {
    if (*error != broker_error_) log(*error + "; retrying");
    broker_error_ = *error;
    broker_backoff_.failed(now);
  }
}

void Bridge::broker_lost(const std::string& why, Clock::time_point now) {
  std::string error;
  if (!refused_.empty())
    error = "the broker at " + broker_.where() + " refused the connection: " + refused_ +
            " (check broker.username and broker.password)";
  else if (broker_up_)
    error = "lost the broker at " + broker_.where() + " (" + why + ")";
  else
    error = "cannot connect to the broker at " + broker_.where() + " (" + why + ")" +
            (config_.broker.tls ? " (check broker.ca_file, and that the broker's certificate names "
                                  "broker.host)"
                                : "");
  if (error != broker_error_) log(error + "; retrying");
  broker_error_ = error;
  broker_.disconnect();
  broker_up_ = false;
  broker_backoff_.failed(now);
}

void Bridge::on_broker_up() {
  broker_up_ = true;
  broker_error_.clear();
  broker_backoff_.succeeded();
  log("connected to the broker at " + broker_.where() + " as " + config_.broker.client_id);
  published_.clear();
  availability_sent_.clear();
  broker_.subscribe(topics_.command());
  if (config_.discovery)
    for (const auto& p : discovery_publications(config_, topics_, version_))
      broker_.publish(p.topic, p.payload, p.retain);
  publish_availability();
  publish_state();
}

void Bridge::publish_availability() {
  const std::string now = behaved_.connected() ? "online" : "offline";
  if (!broker_up_ || now == availability_sent_) return;
  broker_.publish(topics_.availability(), now, true);
  availability_sent_ = now;
}

// Each retained topic when its payload changed (STATUS comes at the configured rate).
void Bridge::publish_state() {
  if (!broker_up_ || !status_.is_object()) return;
  for (const auto& p : state_publications(status_, topics_, returning_)) {
    auto& sent = published_[p.topic];
    if (sent == p.payload) continue;
    broker_.publish(p.topic, p.payload, p.retain);
    sent = p.payload;
  }
}

void Bridge::on_status(const nlohmann::json& status) {
  status_ = status;
  if (status.value("mode", "") != "auto") returning_ = false;
  publish_availability();
  publish_state();
}

void Bridge::on_behaved_message(const nlohmann::json& message) {
  const std::string kind = message.value("class", "");
  if (kind == "STATUS") return on_status(message);
  if (kind != "OK" && kind != "ERROR") return;
  const std::string id = message.value("id", "");
  if (!id.starts_with(request_id_prefix)) return;
  const auto n = std::strtoull(id.c_str() + request_id_prefix.size(), nullptr, 10);
  const auto it = pending_.find(n);
  if (it == pending_.end()) return;
  if (kind == "OK") returning_ = it->second.returning;
  broker_.publish(topics_.result(), command_result(it->second.id, it->second.command, message),
                  false);
  pending_.erase(it);
}

void Bridge::on_command(const std::string& payload) {
  const auto parsed = parse_command(payload);
  if (const auto* error = std::get_if<CommandError>(&parsed)) {
    broker_.publish(topics_.result(), command_refusal(error->id, "", error->message), false);
    return;
  }
  const auto& command = std::get<Command>(parsed);
  if (!behaved_.connected()) {
    const std::string why = behaved_error_.empty() ? "behaved is not connected" : behaved_error_;
    broker_.publish(topics_.result(), command_refusal(command.id, command.name, why), false);
    return;
  }
  const std::uint64_t n = next_request_++;
  auto request = command.request;
  request["id"] = std::string(request_id_prefix) + std::to_string(n);
  if (!behaved_.send(request)) {
    broker_.publish(topics_.result(),
                    command_refusal(command.id, command.name, "behaved is not taking requests"),
                    false);
    return;
  }
  pending_[n] = {command.id, command.name, command.returning, Clock::now()};
}

void Bridge::expire_pending(Clock::time_point now) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (now - it->second.asked < command_timeout) {
      ++it;
      continue;
    }
    broker_.publish(
        topics_.result(),
        command_refusal(it->second.id, it->second.command, "no reply from behaved within 5 s"),
        false);
    it = pending_.erase(it);
  }
}

int Bridge::run(int stop_fd) {
  auto last_keep_alive = Clock::now();
  for (;;) {
    const auto now = Clock::now();
    try_behaved(now);
    try_broker(now);
    pollfd fds[3] = {{stop_fd, POLLIN, 0}, {-1, 0, 0}, {-1, 0, 0}};
    if (behaved_.connected())
      fds[1] = {behaved_.fd(), static_cast<short>(POLLIN | (behaved_.wants_write() ? POLLOUT : 0)),
                0};
    if (broker_.open())
      fds[2] = {broker_.fd(), static_cast<short>(POLLIN | (broker_.wants_write() ? POLLOUT : 0)),
                0};
    // Wake for the next retry, keep-alive or command deadline; at most every 200 ms.
    auto wake = now + std::chrono::milliseconds(200);
    if (!behaved_.connected()) wake = std::min(wake, behaved_backoff_.next);
    if (!broker_.open()) wake = std::min(wake, broker_backoff_.next);
    const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(wake - now).count();
    ::poll(fds, 3, static_cast<int>(std::clamp<long long>(wait_ms, 0, 200)));
    if (fds[0].revents & POLLIN) break;
    const auto after = Clock::now();
    if (fds[1].revents) {
      std::vector<nlohmann::json> messages;
      const bool alive =
          (fds[1].revents & POLLOUT ? behaved_.flush() : true) &&
          (fds[1].revents & (POLLIN | POLLHUP | POLLERR) ? behaved_.read(messages) : true);
      for (const auto& m : messages)
        on_behaved_message(m);
      if (!alive) behaved_lost(behaved_.error(), after);
    }
    if (behaved_.connected() && behaved_.wants_write() && !behaved_.flush())
      behaved_lost(behaved_.error(), after);
    if (fds[2].revents && broker_.open()) {
      bool alive = true;
      if (fds[2].revents & (POLLIN | POLLHUP | POLLERR)) alive = broker_.on_readable();
      if (alive && (fds[2].revents & POLLOUT)) alive = broker_.on_writable();
      if (!alive) broker_lost(broker_.error(), after);
    }
    if (broker_.open() && broker_.wants_write() && !broker_.on_writable())
      broker_lost(broker_.error(), after);
    if (broker_.open() && after - last_keep_alive >= keep_alive_every) {
      last_keep_alive = after;
      if (!broker_.keep_alive()) broker_lost(broker_.error(), after);
    }
    expire_pending(after);
  }
  // A clean stop: say so, since the broker sends the will only when the bridge vanishes.
  if (broker_up_) {
    broker_.publish(topics_.availability(), "offline", true);
    broker_.disconnect();
  }
  log("stopped");
  return 0;
}

}  // namespace behave::mqtt
