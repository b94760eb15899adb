// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// The socket API under load, against a running behaved:
//   0. status requests per second over raw sockets, 1 and 8 clients back to back, each
//      reply read to its newline and not parsed (as redis-benchmark reads redis's), beside
//      redis GET of a value of the same size (bench/api_bench.sh);
//   1. status requests per second and their latency, one client, back to back;
//   2. the control loop's wake lateness, from the daemon's own histogram (STATS), with 64
//      watchers at the tick rate (all read by this program) and with the same 64 connected
//      and not watching, in alternating windows.
// With DAEMON_PID, also the daemon's CPU (of one core) in each kind of window.
//   bench_api SOCKET [SECONDS] [DAEMON_PID]
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "../tests/support/api_client.hpp"
#include "behave/core/histogram.hpp"

namespace {

using behave::test::ApiClient;
using nlohmann::json;
using namespace std::chrono_literals;
using SteadyClock = std::chrono::steady_clock;

using behave::core::Histogram;

// A process's CPU time so far, in seconds: the sum of its threads' run time in
// /proc/PID/task/*/schedstat (nanoseconds; utime and stime count 10 ms clock ticks, too
// coarse for a few seconds at a few per cent).
double cpu_s(long pid) {
  if (pid <= 0) return 0.0;
  std::uint64_t ns = 0;
  std::error_code ec;
  for (const auto& task :
       std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    std::FILE* f = std::fopen((task.path() / "schedstat").c_str(), "r");
    if (!f) continue;
    unsigned long long run_ns = 0;
    if (std::fscanf(f, "%llu", &run_ns) == 1) ns += run_ns;
    std::fclose(f);
  }
  return static_cast<double>(ns) / 1e9;
}

// The daemon's wake-lateness counts, by bucket of behave::core::Histogram (each STATS entry
// gives its bucket's upper bound).
std::vector<std::uint64_t> buckets(ApiClient& c) {
  const auto stats = c.request({{"class", "stats"}});
  std::vector<std::uint64_t> counts(Histogram::bucket_count, 0);
  for (const auto& b : (*stats)["loop"]["wake_lateness_buckets"]) {
    const double le_ns = b["le_us"].get<double>() * 1000.0;
    counts[Histogram::bucket_of(static_cast<std::uint64_t>(std::llround(le_ns)) - 1)] = b["count"];
  }
  return counts;
}

// The middle of bucket i in µs (within 1.6% of any value in it).
double middle_us(std::size_t i) {
  return static_cast<double>(Histogram::bucket_low_ns(i) + Histogram::bucket_low_ns(i + 1)) /
         2000.0;
}

// Quantile of the ticks between two snapshots, in µs.
double quantile(const std::vector<std::uint64_t>& before, const std::vector<std::uint64_t>& after,
                double q) {
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < after.size(); ++i)
    total += after[i] - before[i];
  const auto target = static_cast<std::uint64_t>(q * static_cast<double>(total - 1));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    seen += after[i] - before[i];
    if (seen > target) return middle_us(i);
  }
  return 0;
}

void report(const char* what, const std::vector<std::uint64_t>& a,
            const std::vector<std::uint64_t>& b) {
  std::uint64_t ticks = 0, top = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ticks += b[i] - a[i];
    if (b[i] > a[i]) top = i;
  }
  std::printf("%-34s ticks %6llu  p50 %7.0f us  p99 %8.0f us  max %8.0f us (each within 1.6%%)\n",
              what, static_cast<unsigned long long>(ticks), quantile(a, b, 0.5),
              quantile(a, b, 0.99), middle_us(top));
}

// Raw clients, all on one thread as redis-benchmark's are: each connects, reads its VERSION
// line, then asks for STATUS again as soon as the reply's newline is in.
struct RawClient {
  int fd = -1;
  bool version_read = false;
  std::size_t line = 0;
};

bool connect_raw(RawClient& c, const std::string& socket) {
  c.fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, socket.c_str(), sizeof addr.sun_path - 1);
  return c.fd >= 0 && ::connect(c.fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
}

void raw_status_rate(const std::string& socket, int count, std::chrono::seconds seconds) {
  static constexpr char request[] = "{\"class\":\"status\"}\n";
  std::vector<RawClient> clients(static_cast<std::size_t>(count));
  std::vector<pollfd> fds;
  for (auto& c : clients) {
    if (!connect_raw(c, socket)) return;
    fds.push_back({c.fd, POLLIN, 0});
  }
  std::uint64_t replies = 0;
  std::size_t reply_bytes = 0;
  char buffer[65536];
  const auto end = SteadyClock::now() + seconds;
  while (SteadyClock::now() < end) {
    if (::poll(fds.data(), fds.size(), 100) <= 0) continue;
    for (std::size_t k = 0; k < fds.size(); ++k) {
      if (!(fds[k].revents & POLLIN)) continue;
      auto& c = clients[k];
      const auto n = ::read(c.fd, buffer, sizeof buffer);
      if (n <= 0) return;
      for (ssize_t i = 0; i < n; ++i) {
        ++c.line;
        if (buffer[i] != '\n') continue;
        if (c.version_read) ++replies, reply_bytes = c.line;
        c.version_read = true;
        c.line = 0;
        if (::write(c.fd, request, sizeof request - 1) <= 0) return;
      }
    }
  }
  for (auto& c : clients)
    ::close(c.fd);
  std::printf("status requests, %d raw client(s) on one thread: %.0f /s (replies of %zu bytes)\n",
              count, static_cast<double>(replies) / static_cast<double>(seconds.count()),
              reply_bytes);
}

// The windows of one kind (watchers on, or off), summed: the daemon's CPU, its wake
// lateness and the watch messages delivered.
constexpr int rounds = 8;
struct Window {
  double seconds = 0.0, cpu_s = 0.0;
  std::vector<std::uint64_t> lateness = std::vector<std::uint64_t>(Histogram::bucket_count, 0);
  std::uint64_t messages = 0;

  void measure(ApiClient& c, long pid, std::chrono::milliseconds length,
               const std::atomic<std::uint64_t>& received) {
    const auto late_before = buckets(c);
    const auto messages_before = received.load();
    const double cpu_before = ::cpu_s(pid);
    const auto start = SteadyClock::now();
    std::this_thread::sleep_for(length);
    cpu_s += ::cpu_s(pid) - cpu_before;
    seconds += std::chrono::duration<double>(SteadyClock::now() - start).count();
    messages += received.load() - messages_before;
    const auto late_after = buckets(c);
    for (std::size_t i = 0; i < lateness.size(); ++i)
      lateness[i] += late_after[i] - late_before[i];
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_api SOCKET [SECONDS]\n");
    return 2;
  }
  const std::string socket = argv[1];
  const auto seconds = std::chrono::seconds(argc > 2 ? std::atoi(argv[2]) : 20);
  const long daemon_pid = argc > 3 ? std::atol(argv[3]) : 0;

  raw_status_rate(socket, 1, seconds);  // before `c` connects: it would idle out meanwhile
  raw_status_rate(socket, 8, seconds);
  ApiClient c(socket);
  if (!c.receive_class("VERSION")) {
    std::fprintf(stderr, "no daemon on %s\n", socket.c_str());
    return 3;
  }
  std::vector<double> latency_us;
  const auto end = SteadyClock::now() + seconds;
  while (SteadyClock::now() < end) {
    const auto start = SteadyClock::now();
    if (!c.request({{"class", "status"}})) return 1;
    latency_us.push_back(
        std::chrono::duration<double, std::micro>(SteadyClock::now() - start).count());
  }
  std::sort(latency_us.begin(), latency_us.end());
  std::printf(
      "status requests, one client back to back: %.0f /s; latency p50 %.0f us, p99 %.0f us, max "
      "%.0f us\n",
      static_cast<double>(latency_us.size()) / static_cast<double>(seconds.count()),
      latency_us[latency_us.size() / 2], latency_us[latency_us.size() * 99 / 100],
      latency_us.back());

  // The 64 watchers stay connected throughout; the windows alternate between all of them
  // watching at the top rate and none, so a drift in the machine's load falls on both alike.
  std::vector<std::unique_ptr<ApiClient>> watchers;
  for (int i = 0; i < 64; ++i)
    watchers.push_back(std::make_unique<ApiClient>(socket));
  std::atomic<bool> reading{true};
  std::atomic<std::uint64_t> received{0};
  std::thread reader([&] {
    std::vector<pollfd> fds;
    for (auto& w : watchers)
      fds.push_back({w->fd(), POLLIN, 0});
    char chunk[65536];
    while (reading) {
      if (::poll(fds.data(), fds.size(), 100) <= 0) continue;
      for (auto& f : fds) {
        if (f.revents & POLLIN) {
          const auto n = ::read(f.fd, chunk, sizeof chunk);
          if (n > 0) received += static_cast<std::uint64_t>(std::count(chunk, chunk + n, '\n'));
        }
      }
    }
  });
  const auto watch = [&](bool on) {
    for (auto& w : watchers)
      w->send(on ? json{{"class", "watch"}, {"rate_hz", 1000}}  // capped at the tick rate
                 : json{{"class", "watch"}, {"enable", false}});
    std::this_thread::sleep_for(300ms);  // let the change settle
  };
  Window quiet, busy;
  const auto window = std::chrono::duration_cast<std::chrono::milliseconds>(seconds) / rounds;
  for (int round = 0; round < rounds; ++round) {
    quiet.measure(c, daemon_pid, window, received);
    watch(true);
    busy.measure(c, daemon_pid, window, received);
    watch(false);
  }
  reading = false;
  reader.join();
  const std::vector<std::uint64_t> none(Histogram::bucket_count, 0);
  report("wake lateness, no watchers", none, quiet.lateness);
  report("wake lateness, 64 watchers", none, busy.lateness);
  std::printf("watch messages received: %llu (%.0f /s)\n",
              static_cast<unsigned long long>(busy.messages),
              static_cast<double>(busy.messages) / busy.seconds);
  if (daemon_pid > 0) {
    const double added_s = busy.cpu_s / busy.seconds - quiet.cpu_s / quiet.seconds;
    const auto messages = static_cast<double>(std::max<std::uint64_t>(busy.messages, 1));
    std::printf(
        "daemon CPU, of one core, %d alternating windows of %.1f s each: %.2f%% with no "
        "watchers, %.2f%% with 64 watchers: %+.2f%% (%.2f us a message)\n",
        rounds, quiet.seconds / rounds, 100.0 * quiet.cpu_s / quiet.seconds,
        100.0 * busy.cpu_s / busy.seconds, 100.0 * added_s,
        1e6 * added_s * busy.seconds / messages);
  }
  const auto stats = c.request({{"class", "stats"}});
  std::printf("api counters: %s\n", (*stats)["api"].dump().c_str());
}
