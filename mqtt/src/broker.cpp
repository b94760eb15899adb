// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "broker.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace behave::mqtt {
namespace {

// libmosquitto wants its library set up once per process.
struct Library {
  Library() { mosquitto_lib_init(); }
  ~Library() { mosquitto_lib_cleanup(); }
};
void ensure_library() {
  static Library library;
}

Broker& self(void* p) {
  return *static_cast<Broker*>(p);
}

}  // namespace

Broker::Broker(const BrokerConfig& config, std::string will_topic, Handlers handlers)
    : config_(config), handlers_(std::move(handlers)) {
  ensure_library();
  client_ = mosquitto_new(config_.client_id.c_str(), true, this);
  if (!client_)
    throw std::runtime_error("cannot create an MQTT client: " + std::string(std::strerror(errno)));
  if (!config_.username.empty())
    mosquitto_username_pw_set(client_, config_.username.c_str(),
                              config_.password.empty() ? nullptr : config_.password.c_str());
  mosquitto_will_set(client_, will_topic.c_str(), 7, "offline", 1, true);
  // A command's result is one small packet: without this, Nagle's algorithm holds it until
  // the broker's delayed ACK (about 40 ms).
  mosquitto_int_option(client_, MOSQ_OPT_TCP_NODELAY, 1);
  mosquitto_connect_callback_set(client_, [](mosquitto*, void* p, int rc) {
    auto& b = self(p);
    if (rc == 0) {
      if (b.handlers_.connected) b.handlers_.connected();
    } else if (b.handlers_.refused) {
      b.handlers_.refused(mosquitto_connack_string(rc));
    }
  });
  mosquitto_message_callback_set(client_, [](mosquitto*, void* p, const mosquitto_message* m) {
    auto& b = self(p);
    if (b.handlers_.message && m && m->topic)
      b.handlers_.message(m->topic, std::string(static_cast<const char*>(m->payload),
                                                static_cast<std::size_t>(m->payloadlen)));
  });
}

Broker::~Broker() {
  if (client_) {
    if (open_) mosquitto_disconnect(client_);
    mosquitto_destroy(client_);
  }
}

std::string Broker::where() const {
  return (config_.tls ? "mqtts://" : "mqtt://") + config_.host + ":" + std::to_string(config_.port);
}

std::optional<std::string> Broker::connect() {
  if (config_.tls) {
    const char* ca = config_.ca_file.empty() ? nullptr : config_.ca_file.c_str();
    const char* path = ca ? nullptr : "/etc/ssl/certs";
    const int rc = mosquitto_tls_set(
        client_, ca, path, config_.cert_file.empty() ? nullptr : config_.cert_file.c_str(),
        config_.key_file.empty() ? nullptr : config_.key_file.c_str(), nullptr);
    if (rc != MOSQ_ERR_SUCCESS) return "TLS set-up failed: " + std::string(mosquitto_strerror(rc));
  }
  // Asynchronous: the TCP connect goes on in the poll loop, so a broker host that swallows
  // packets does not stall the bridge for the kernel's connect timeout (the name lookup
  // still blocks).
  const int rc =
      mosquitto_connect_async(client_, config_.host.c_str(), static_cast<int>(config_.port),
                              static_cast<int>(config_.keepalive_s));
  if (rc != MOSQ_ERR_SUCCESS) {
    const std::string why = rc == MOSQ_ERR_ERRNO ? std::strerror(errno) : mosquitto_strerror(rc);
    return "cannot connect to the broker at " + where() + ": " + why;
  }
  open_ = true;
  return std::nullopt;
}

void Broker::disconnect() {
  if (open_) {
    mosquitto_disconnect(client_);
    mosquitto_loop_write(client_, 1);  // the DISCONNECT on its way
  }
  open_ = false;
}

int Broker::fd() const {
  return open_ ? mosquitto_socket(client_) : -1;
}

bool Broker::wants_write() const {
  return open_ && mosquitto_want_write(client_);
}

bool Broker::check(int rc, const char* doing) {
  if (rc == MOSQ_ERR_SUCCESS) return true;
  error_ = std::string(doing) + ": " +
           (rc == MOSQ_ERR_ERRNO ? std::strerror(errno) : mosquitto_strerror(rc));
  open_ = false;
  return false;
}

bool Broker::on_readable() {
  return check(mosquitto_loop_read(client_, 1), "the broker connection");
}
bool Broker::on_writable() {
  return check(mosquitto_loop_write(client_, 1), "the broker connection");
}
bool Broker::keep_alive() {
  return check(mosquitto_loop_misc(client_), "the broker connection");
}

void Broker::publish(const std::string& topic, const std::string& payload, bool retain, int qos) {
  if (!open_) return;
  mosquitto_publish(client_, nullptr, topic.c_str(), static_cast<int>(payload.size()),
                    payload.data(), qos, retain);
}

void Broker::subscribe(const std::string& topic) {
  if (open_) mosquitto_subscribe(client_, nullptr, topic.c_str(), 1);
}

}  // namespace behave::mqtt
