// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A real mosquitto broker started by the test on a free port, and an MQTT client (libmosquitto,
// its own thread) that records every message it is sent, for behave-mqtt's tests.
#include <mosquitto.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <concepts>
#include <condition_variable>
#include <csignal>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace behave::test {

using namespace std::chrono_literals;

inline int free_tcp_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t size = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size);
  ::close(fd);
  return ntohs(a.sin_port);
}

inline bool port_answers(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool up = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return up;
}

// A CA (ca.crt) and a certificate it signed for 127.0.0.1 (server.crt, server.key) in dir,
// made with openssl; and a second CA (other-ca.crt) that signed nothing here.
inline bool make_test_certificates(const std::string& dir) {
  const std::string script =
      "set -e; cd '" + dir +
      "'; key='-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes';"
      " openssl req -x509 $key -keyout ca.key -out ca.crt -days 2 -subj /CN=behave-test-ca;"
      " openssl req -x509 $key -keyout other-ca.key -out other-ca.crt -days 2 -subj /CN=other;"
      " openssl req $key -keyout server.key -out server.csr -subj /CN=127.0.0.1;"
      " printf 'subjectAltName=IP:127.0.0.1\\n' > san.ext;"
      " openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial"
      " -out server.crt -days 2 -extfile san.ext; chmod 0644 server.key";
  Process openssl({"/bin/sh", "-c", script});
  return openssl.wait_exit(30s) == 0;
}

// mosquitto on 127.0.0.1:port, anonymous unless a user is given; with a TLS directory (from
// make_test_certificates) also a TLS listener on tls_port. kill() kills it hard.
class Broker {
 public:
  Broker(std::string dir, std::string user = "", std::string password = "",
         std::string tls_dir = "")
      : dir_(std::move(dir)), port_(free_tcp_port()), user_(std::move(user)) {
    std::ofstream conf(dir_ + "/mosquitto.conf");
    conf << "persistence false\n";
    if (!tls_dir.empty()) {
      tls_port_ = free_tcp_port();
      conf << "listener " << tls_port_ << " 127.0.0.1\ncafile " << tls_dir << "/ca.crt\ncertfile "
           << tls_dir << "/server.crt\nkeyfile " << tls_dir << "/server.key\n";
    }
    conf << "listener " << port_ << " 127.0.0.1\n";
    if (user_.empty()) {
      conf << "allow_anonymous true\n";
    } else {
      // mosquitto_passwd's format is user:hash; the broker reads it after dropping root.
      Process passwd(
          {"/usr/bin/mosquitto_passwd", "-b", "-c", dir_ + "/passwords", user_, password});
      passwd.wait_exit(10s);
      ::chmod((dir_ + "/passwords").c_str(), 0644);
      conf << "allow_anonymous false\npassword_file " << dir_ << "/passwords\n";
    }
    if (::geteuid() == 0) conf << "user root\n";
    conf.close();
    start();
  }
  bool start() {
    process_ = std::make_unique<Process>(
        std::vector<std::string>{"/usr/sbin/mosquitto", "-c", dir_ + "/mosquitto.conf"});
    // It says when it is listening (on stderr, as a foreground broker logs).
    up_ = process_->wait_for_stderr(" running", 10s) && port_answers(port_);
    return up_;
  }
  void kill() {
    process_->signal(SIGKILL);
    process_->wait_exit(10s);
  }
  int port() const { return port_; }
  int tls_port() const { return tls_port_; }
  bool up() const { return up_; }

 private:
  std::string dir_;
  int port_;
  int tls_port_ = 0;
  std::string user_;
  std::unique_ptr<Process> process_;
  bool up_ = false;
};

// An MQTT client that subscribes to `filter` and keeps every message, retained or not.
class Subscriber {
 public:
  struct Message {
    std::string topic, payload;
    bool retained = false;
  };

  Subscriber(int port, const std::string& filter) {
    mosquitto_lib_init();
    client_ = mosquitto_new(nullptr, true, this);
    mosquitto_message_callback_set(client_, [](mosquitto*, void* self, const mosquitto_message* m) {
      auto& s = *static_cast<Subscriber*>(self);
      std::lock_guard lock(s.mutex_);
      s.messages_.push_back({m->topic,
                             std::string(static_cast<const char*>(m->payload),
                                         static_cast<std::size_t>(m->payloadlen)),
                             m->retain});
      s.changed_.notify_all();
    });
    mosquitto_connect_callback_set(client_, [](mosquitto* c, void* self, int rc) {
      auto& s = *static_cast<Subscriber*>(self);
      if (rc == 0) mosquitto_subscribe(c, nullptr, s.filter_.c_str(), 1);
    });
    filter_ = filter;
    mosquitto_reconnect_delay_set(client_, 1, 1, false);
    connected_ = mosquitto_connect(client_, "127.0.0.1", port, 30) == MOSQ_ERR_SUCCESS;
    mosquitto_loop_start(client_);
  }
  ~Subscriber() {
    mosquitto_disconnect(client_);
    mosquitto_loop_stop(client_, true);
    mosquitto_destroy(client_);
  }
  bool connected() const { return connected_; }
  void publish(const std::string& topic, const std::string& payload) {
    mosquitto_publish(client_, nullptr, topic.c_str(), static_cast<int>(payload.size()),
                      payload.data(), 1, false);
  }

  // The first message since index `from` on `topic` that `match` takes, within `timeout`.
  template <std::predicate<const Message&> Match>
  std::optional<Message> wait_for(const std::string& topic, Match match,
                                  std::chrono::milliseconds timeout = 15s, std::size_t from = 0) {
    std::unique_lock lock(mutex_);
    std::optional<Message> found;
    changed_.wait_for(lock, timeout, [&] {
      for (std::size_t i = from; i < messages_.size(); ++i)
        if (messages_[i].topic == topic && match(messages_[i])) {
          found = messages_[i];
          return true;
        }
      return false;
    });
    return found;
  }
  std::optional<Message> wait_for(const std::string& topic, const std::string& payload,
                                  std::chrono::milliseconds timeout = 15s, std::size_t from = 0) {
    return wait_for(
        topic, [&](const Message& m) { return m.payload == payload; }, timeout, from);
  }
  std::size_t count() {
    std::lock_guard lock(mutex_);
    return messages_.size();
  }
  std::vector<Message> messages() {
    std::lock_guard lock(mutex_);
    return messages_;
  }

 private:
  mosquitto* client_ = nullptr;
  std::string filter_;
  bool connected_ = false;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Message> messages_;
};

}  // namespace behave::test
