// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behavectl: the command-line client of behaved's socket API (api/PROTOCOL.md).
// Exit codes: 0 done, 1 refused or failed, 2 usage, 3 daemon unreachable.
#include <signal.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <iostream>

#include "behave/socket_path.hpp"
#include "client.hpp"
#include "format.hpp"
#include "record.hpp"

namespace {

using nlohmann::json;
using namespace std::chrono_literals;

constexpr int exit_done = 0, exit_failed = 1, exit_usage = 2, exit_unreachable = 3;

std::atomic<bool> interrupted{false};
void on_interrupt(int) {
  interrupted = true;
}

struct Options {
  std::string socket;
  bool json_output = false;
  double rate_hz = 2.0;
  double for_s = 0.0;
  std::string argument;
  double left_mm_s = 0, right_mm_s = 0;
};

// The first reply that is not an event (events may arrive in between when watching).
std::optional<json> reply(behave::cli::Client& client) {
  while (auto message = client.receive(5s)) {
    if (message->value("class", "") != "EVENT") return message;
  }
  return std::nullopt;
}

int print_reply(const std::optional<json>& message, const Options& o, behave::cli::Client& client,
                std::string (*human)(const json&)) {
  if (!message) {
    std::cerr << "behavectl: no reply: " << client.error() << '\n';
    return exit_failed;
  }
  if (message->value("class", "") == "ERROR") {
    if (o.json_output) std::cout << message->dump() << '\n';
    std::cerr << "behavectl: " << message->value("message", "refused") << '\n';
    return exit_failed;
  }
  if (o.json_output) {
    std::cout << message->dump() << '\n';
  } else if (human) {
    std::cout << human(*message);
  } else {
    std::cout << "ok\n";
  }
  return exit_done;
}

int simple(behave::cli::Client& client, const Options& o, json request,
           std::string (*human)(const json&)) {
  if (!client.send(request)) return exit_unreachable;
  return print_reply(reply(client), o, client, human);
}

int watch(behave::cli::Client& client, const Options& o) {
  if (!client.send({{"class", "watch"}, {"rate_hz", o.rate_hz}})) return exit_unreachable;
  const bool live = !o.json_output && ::isatty(STDOUT_FILENO);
  while (!interrupted) {
    auto message = client.receive(2s);
    if (!message) {
      if (interrupted) break;
      if (client.error() == "timed out") continue;
      std::cerr << "behavectl: " << client.error() << '\n';
      return exit_unreachable;
    }
    const auto cls = message->value("class", "");
    if (o.json_output) {
      std::cout << message->dump() << std::endl;
    } else if (cls == "STATUS") {
      if (live) {
        std::cout << "\x1b[H\x1b[2J" << behave::cli::format_status(*message) << std::flush;
      } else {
        std::cout << behave::cli::format_status_line(*message) << std::endl;
      }
    } else if (cls == "EVENT") {
      std::cout << behave::cli::format_event(*message) << std::endl;
    } else if (cls == "ERROR") {
      std::cerr << "behavectl: " << message->value("message", "") << '\n';
      return exit_failed;
    }
  }
  return exit_done;
}

// Renews the drive every 200 ms (inside the daemon's dead-man timeout) for --for seconds,
// then stops; without --for, one request that lapses by itself.
int drive(behave::cli::Client& client, const Options& o) {
  const json request{{"class", "drive"}, {"left_mm_s", o.left_mm_s}, {"right_mm_s", o.right_mm_s}};
  if (o.for_s <= 0) return simple(client, o, request, nullptr);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.for_s);
  int status = exit_done;
  while (!interrupted && std::chrono::steady_clock::now() < end) {
    auto renewed = request;
    renewed["for_s"] = std::min(
        0.5, std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count());
    if (!client.send(renewed)) return exit_unreachable;
    auto answer = reply(client);
    if (!answer || answer->value("class", "") == "ERROR")
      return print_reply(answer, o, client, nullptr);
    // Wait out the renewal interval on the socket, so events are still read.
    client.receive(200ms);
  }
  client.send({{"class", "drive"}, {"left_mm_s", 0}, {"right_mm_s", 0}});
  status = print_reply(reply(client), o, client, nullptr);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"behavectl: status and control of behaved, the iRobot Create 2 behaviour daemon"};
  app.set_version_flag("--version", "behavectl " BEHAVE_VERSION);
  app.set_help_all_flag("--help-all", "print the help of every subcommand and exit");
  Options o;
  app.add_option("--socket", o.socket, "the daemon's API socket (default: where behaved puts it)");
  app.add_flag("--json", o.json_output, "print the daemon's JSON objects, one per line");
  app.require_subcommand(1);
  auto* status = app.add_subcommand("status", "show the mode, the robot and the behaviours");
  auto* watch_cmd = app.add_subcommand("watch", "show status live, and events, until interrupted");
  watch_cmd->add_option("--rate", o.rate_hz, "status updates per second (up to the tick rate)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  auto* mode = app.add_subcommand("mode", "change the daemon's mode");
  mode->add_option("MODE", o.argument, "idle, auto, manual, dock or undock")
      ->required()
      ->check(CLI::IsMember({"idle", "auto", "manual", "dock", "undock"}));
  auto* enable = app.add_subcommand("enable", "enable a behaviour");
  enable->add_option("NAME", o.argument, "the behaviour's name")->required();
  auto* disable = app.add_subcommand("disable", "disable a behaviour");
  disable->add_option("NAME", o.argument, "the behaviour's name")->required();
  auto* drive_cmd =
      app.add_subcommand("drive", "drive the wheels (manual mode), renewed for --for seconds");
  drive_cmd->add_option("LEFT", o.left_mm_s, "left wheel, mm/s")->required();
  drive_cmd->add_option("RIGHT", o.right_mm_s, "right wheel, mm/s")->required();
  drive_cmd->add_option("--for", o.for_s, "seconds to keep driving, then stop")
      ->check(CLI::PositiveNumber);
  auto* reload =
      app.add_subcommand("reload", "re-read the config (like SIGHUP); fails if it was refused");
  auto* locate =
      app.add_subcommand("locate", "the robot plays a short chirp, to be found; it does not move");
  auto* stats =
      app.add_subcommand("stats", "loop timing, behaviour step times, link and API counters");
  behave::cli::RecordOptions recording;
  auto* record_cmd = app.add_subcommand(
      "record", "write a recording of the link and the decisions to FILE, until interrupted");
  record_cmd->add_option("FILE", recording.path, "the recording to write (docs/recording.md)")
      ->required();
  record_cmd->add_option("--duration", recording.duration_s, "stop after this many seconds")
      ->check(CLI::PositiveNumber);
  record_cmd->add_flag("--quiet", recording.quiet, "no summary on stderr at the end");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_done : exit_usage;
  }
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  const std::string path = o.socket.empty() ? behave::default_socket_path_to_connect() : o.socket;
  behave::cli::Client client;
  if (auto error = client.connect(path, o.socket.empty())) {
    std::cerr << "behavectl: " << *error << '\n';
    return exit_unreachable;
  }
  if (*status) return simple(client, o, {{"class", "status"}}, behave::cli::format_status);
  if (*stats) return simple(client, o, {{"class", "stats"}}, behave::cli::format_stats);
  if (*watch_cmd) return watch(client, o);
  if (*mode) return simple(client, o, {{"class", "mode"}, {"mode", o.argument}}, nullptr);
  if (*enable) return simple(client, o, {{"class", "enable"}, {"name", o.argument}}, nullptr);
  if (*disable) return simple(client, o, {{"class", "disable"}, {"name", o.argument}}, nullptr);
  if (*drive_cmd) return drive(client, o);
  if (*reload) return simple(client, o, {{"class", "reload"}}, nullptr);
  if (*locate) return simple(client, o, {{"class", "locate"}}, nullptr);
  if (*record_cmd) return behave::cli::record(client, recording, interrupted);
  return exit_usage;
}
