// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/log.hpp"

#include <spdlog/async.h>
#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace behave::io {
namespace {

// "<N>" as sd-daemon(3) reads it from a service's stderr.
class JournalPrefix : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    static constexpr const char* prefixes[] = {"<7>", "<7>", "<6>", "<4>", "<3>", "<2>", "<6>"};
    const char* prefix = prefixes[static_cast<int>(msg.level)];
    dest.append(prefix, prefix + 3);
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<JournalPrefix>();
  }
};

constexpr std::size_t queue_lines = 1024;  // about 400 KiB, all of it resident
bool asynchronous = false;

void configure(spdlog::logger& logger, bool debug) {
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  if (stderr_log_style() == LogStyle::terminal)
    formatter->set_pattern("%Y-%m-%d %H:%M:%S.%e %l: %v");
  else
    formatter->add_flag<JournalPrefix>('*').set_pattern("%*%v");
  logger.set_formatter(std::move(formatter));
  logger.set_level(debug ? spdlog::level::debug : spdlog::level::info);
  logger.flush_on(spdlog::level::debug);
}

}  // namespace

LogStyle stderr_log_style() {
  return ::isatty(STDERR_FILENO) ? LogStyle::terminal : LogStyle::journal;
}

void init_logging(bool debug) {
  auto logger = spdlog::stderr_logger_mt("behaved");
  configure(*logger, debug);
  spdlog::set_default_logger(logger);
}

void log_asynchronously() {
  if (asynchronous) return;
  const bool debug = spdlog::default_logger()->should_log(spdlog::level::debug);
  spdlog::init_thread_pool(queue_lines, 1);
  auto sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  auto logger = std::make_shared<spdlog::async_logger>(
      "behaved-async", sink, spdlog::thread_pool(), spdlog::async_overflow_policy::overrun_oldest);
  configure(*logger, debug);
  spdlog::set_default_logger(logger);
  asynchronous = true;
}

void stop_logging_asynchronously() {
  if (!asynchronous) return;
  auto logger = spdlog::default_logger();  // released below, after the join
  const bool debug = logger->should_log(spdlog::level::debug);
  spdlog::shutdown();  // drops every logger and joins the pool's thread
  asynchronous = false;
  init_logging(debug);
  logger.reset();
}

std::uint64_t log_lines_dropped() {
  return asynchronous ? spdlog::thread_pool()->overrun_counter() : 0;
}

void flush_logs_within(std::chrono::milliseconds limit) {
  spdlog::default_logger()->flush();
  if (!asynchronous) return;
  const auto until = std::chrono::steady_clock::now() + limit;
  while (spdlog::thread_pool()->queue_size() > 0 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

}  // namespace behave::io
