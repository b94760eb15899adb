// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/device_watch.hpp"

#include <sys/inotify.h>
#include <unistd.h>

#include <cstring>

#include "behave/io/log.hpp"

namespace behave::io {

namespace {
constexpr std::uint32_t appearance_events = IN_CREATE | IN_MOVED_TO | IN_ATTRIB;
// The watched directory itself going away means the nearest existing one has changed.
constexpr std::uint32_t directory_gone = IN_DELETE_SELF | IN_MOVE_SELF | IN_IGNORED;
}  // namespace

WatchPoint watch_point(const std::filesystem::path& device) {
  const auto absolute = std::filesystem::absolute(device).lexically_normal();
  std::filesystem::path name = absolute.filename();
  std::filesystem::path directory = absolute.parent_path();
  std::error_code ec;
  while (!std::filesystem::is_directory(directory, ec) && directory.has_relative_path()) {
    name = directory.filename();
    directory = directory.parent_path();
  }
  return {directory, name.string()};
}

DeviceWatch::DeviceWatch(asio::io_context& io) : io_(io), inotify_(io) {}

DeviceWatch::~DeviceWatch() {
  cancel();
}

bool DeviceWatch::arm(const std::string& device, Appeared appeared) {
  cancel();
  if (!inotify_.is_open()) {
    const int fd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd < 0) {
      spdlog::warn("inotify unavailable ({}): polling for {}", std::strerror(errno), device);
      return false;
    }
    inotify_.assign(fd);
  }
  const auto point = watch_point(device);
  watch_ = ::inotify_add_watch(inotify_.native_handle(), point.directory.c_str(),
                               appearance_events | directory_gone | IN_ONLYDIR);
  if (watch_ < 0) {
    spdlog::warn("cannot watch {} ({}): polling for {}", point.directory.string(),
                 std::strerror(errno), device);
    return false;
  }
  awaited_name_ = point.name;
  appeared_ = std::move(appeared);
  read();
  std::error_code ec;
  if (std::filesystem::exists(device, ec))
    asio::post(io_, [this, g = generation_] {
      if (g == generation_) fire();
    });
  return true;
}

void DeviceWatch::cancel() {
  ++generation_;
  appeared_ = nullptr;
  if (watch_ >= 0 && inotify_.is_open()) ::inotify_rm_watch(inotify_.native_handle(), watch_);
  watch_ = -1;
  if (inotify_.is_open()) {
    boost::system::error_code ignored;
    inotify_.cancel(ignored);
  }
}

void DeviceWatch::read() {
  inotify_.async_read_some(
      asio::buffer(buffer_),
      [this, g = generation_](const boost::system::error_code& ec, std::size_t n) {
        if (ec || g != generation_) return;
        on_events(n);
      });
}

void DeviceWatch::on_events(std::size_t bytes) {
  bool relevant = false;
  for (std::size_t at = 0; at + sizeof(inotify_event) <= bytes;) {
    inotify_event event;
    std::memcpy(&event, buffer_.data() + at, sizeof event);
    const char* name = buffer_.data() + at + sizeof event;
    if (event.wd == watch_) {
      if (event.mask & directory_gone) relevant = true;
      if ((event.mask & appearance_events) && event.len > 0 && awaited_name_ == name)
        relevant = true;
    }
    at += sizeof event + event.len;
  }
  if (relevant) {
    fire();
    return;
  }
  read();
}

void DeviceWatch::fire() {
  auto appeared = std::move(appeared_);
  cancel();
  if (appeared) appeared();
}

}  // namespace behave::io
