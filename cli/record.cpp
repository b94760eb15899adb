// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "record.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "behave/oi/recording.hpp"

namespace behave::cli {

namespace {

using namespace std::chrono_literals;

// Whole records at a time, straight to the file (no stdio buffer): a power cut loses at
// most the chunk being written, and the reader stops cleanly before it.
bool write_all(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const auto n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

struct Tally {
  std::uint64_t bytes = 0;
  std::uint64_t by_kind[7] = {};
};

void summarise(const RecordOptions& o, const Tally& t, std::chrono::steady_clock::duration took) {
  if (o.quiet) return;
  const double s = std::chrono::duration<double>(took).count();
  const double mib_per_hour = s > 0 ? t.bytes / s * 3600.0 / (1024.0 * 1024.0) : 0.0;
  std::fprintf(
      stderr,
      "behavectl: recorded %llu bytes in %.1f s to %s (%.1f MiB/hour): %llu reads from "
      "the robot, %llu commands to it, %llu decisions, %llu requests\n",
      static_cast<unsigned long long>(t.bytes), s, o.path.c_str(), mib_per_hour,
      static_cast<unsigned long long>(t.by_kind[2]), static_cast<unsigned long long>(t.by_kind[3]),
      static_cast<unsigned long long>(t.by_kind[4]), static_cast<unsigned long long>(t.by_kind[5]));
}

}  // namespace

int record(Client& client, const RecordOptions& o, const std::atomic<bool>& interrupted) {
  const int fd = ::open(o.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    std::cerr << "behavectl: cannot write " << o.path << ": " << std::strerror(errno) << '\n';
    return 1;
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (!client.send({{"class", "record"}})) return 3;
  const auto started = std::chrono::steady_clock::now();
  const auto until = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(o.duration_s));
  oi::RecordingDecoder check;  // what is written is read back as it goes
  Tally tally;
  while (!interrupted && (o.duration_s <= 0 || std::chrono::steady_clock::now() < until)) {
    auto message = client.receive(500ms);
    if (!message) {
      if (client.error() == "timed out" || interrupted) continue;
      std::cerr << "behavectl: " << client.error() << " (" << o.path
                << " holds what came before, whole)\n";
      summarise(o, tally, std::chrono::steady_clock::now() - started);
      return 3;
    }
    const auto cls = message->value("class", "");
    if (cls == "ERROR") {
      std::cerr << "behavectl: " << message->value("message", "") << '\n';
      return 1;
    }
    if (cls != "REC") continue;  // the RECORD reply; events
    const auto bytes = oi::base64_decode(message->value("data", ""));
    if (!bytes) {
      std::cerr << "behavectl: a REC line that is not base64; stopping\n";
      return 1;
    }
    for (const auto& r : check.feed(*bytes))
      ++tally.by_kind[static_cast<std::size_t>(r.kind) % 7];
    if (!check.error().empty()) {
      std::cerr << "behavectl: the daemon sent a damaged record: " << check.error() << '\n';
      return 1;
    }
    if (!write_all(fd, *bytes)) {
      std::cerr << "behavectl: writing " << o.path << ": " << std::strerror(errno) << '\n';
      return 1;
    }
    tally.bytes += bytes->size();
  }
  summarise(o, tally, std::chrono::steady_clock::now() - started);
  return 0;
}

}  // namespace behave::cli
