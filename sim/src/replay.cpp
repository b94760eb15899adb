// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/sim/replay.hpp"

#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "behave/oi/recording.hpp"
#include "behave/sim/pty.hpp"
#include "behave/sim/recording_file.hpp"

namespace behave::sim {

namespace {

using Steady = std::chrono::steady_clock;

struct HostBytes {
  std::uint64_t bytes = 0;
  bool echo = false;
  // Reads what the host wrote, if anything; true if it wrote.
  bool drain(int fd) {
    std::uint8_t buffer[512];
    bool any = false;
    for (;;) {
      const auto n = ::read(fd, buffer, sizeof buffer);
      if (n <= 0) return any;
      any = true;
      bytes += static_cast<std::uint64_t>(n);
      if (echo) {
        std::printf("host data=");
        for (ssize_t i = 0; i < n; ++i)
          std::printf(i ? ",%d" : "%d", buffer[i]);
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
};

// Waits until `when`, reading the host's bytes meanwhile; false if stopped.
bool wait_until(Steady::time_point when, int fd, HostBytes& host, const std::atomic<bool>& stop) {
  for (;;) {
    if (stop) return false;
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(when - Steady::now());
    if (left.count() <= 0) return true;
    pollfd p{fd, POLLIN, 0};
    ::poll(&p, 1, static_cast<int>(std::min<std::int64_t>(left.count(), 100)));
    if (p.revents & POLLIN) host.drain(fd);
  }
}

bool write_all(int fd, const std::vector<std::uint8_t>& bytes, const std::atomic<bool>& stop) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const auto n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return false;
    if (stop) return false;
    pollfd p{fd, POLLOUT, 0};
    ::poll(&p, 1, 100);
  }
  return true;
}

}  // namespace

int replay(const ReplayOptions& o, const std::atomic<bool>& stop) {
  RecordingFile file(o.recording_path);
  if (!file.opened()) {
    std::cerr << "behave-sim: cannot read " << o.recording_path << ": " << std::strerror(errno)
              << '\n';
    return 1;
  }
  auto pty = Pty::open(o.link_path);
  if (!pty) {
    std::cerr << "behave-sim: " << pty.error() << '\n';
    return 1;
  }
  std::printf("behave-sim replay: %s on %s -> %s\n", o.recording_path.c_str(), o.link_path.c_str(),
              pty->slave_path().c_str());
  std::fflush(stdout);
  HostBytes host{0, o.echo};
  const int fd = pty->master_fd();
  if (o.wait_for_host) {
    while (!stop && !host.drain(fd)) {
      pollfd p{fd, POLLIN, 0};
      ::poll(&p, 1, 100);
    }
  }
  std::optional<std::chrono::nanoseconds> first_at;
  Steady::time_point started = Steady::now();
  std::uint64_t reads = 0, bytes = 0;
  while (auto r = file.next()) {
    if (r->kind != oi::RecordKind::from_robot) continue;
    if (!first_at) first_at = r->at;
    const auto offset =
        std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double, std::nano>(
            static_cast<double>((r->at - *first_at).count()) / o.speed));
    if (!wait_until(started + offset, fd, host, stop)) break;
    if (!write_all(fd, r->payload, stop)) {
      std::cerr << "behave-sim: writing the pty: " << std::strerror(errno) << '\n';
      return 1;
    }
    ++reads;
    bytes += r->payload.size();
  }
  // Closing the pty drops what the host has not read yet: let it read the end first. The
  // kernel moves written bytes to the host's side a little later, so the queue is looked at
  // only after a pause, and must stay empty for two looks.
  const auto drain_by = Steady::now() + std::chrono::seconds(2);
  for (int empty_looks = 0; empty_looks < 2 && !stop && Steady::now() < drain_by;) {
    wait_until(Steady::now() + std::chrono::milliseconds(25), fd, host, stop);
    int unread = 0;
    const bool known = ::ioctl(pty->slave_fd(), FIONREAD, &unread) == 0;
    empty_looks = known && unread == 0 ? empty_looks + 1 : 0;
  }
  const double took = std::chrono::duration<double>(Steady::now() - started).count();
  std::printf("replayed %llu reads (%llu bytes) in %.2f s; the host sent %llu bytes\n",
              static_cast<unsigned long long>(reads), static_cast<unsigned long long>(bytes), took,
              static_cast<unsigned long long>(host.bytes));
  std::fflush(stdout);
  if (const auto ended = file.ended(); !ended.empty() && !stop) {
    std::cerr << "behave-sim: " << o.recording_path << ": " << ended
              << " (everything before it was served)\n";
    return 1;
  }
  return 0;
}

}  // namespace behave::sim
