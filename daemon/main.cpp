// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// behaved: the behaviour-based control daemon for the iRobot Create 2.
#include <fcntl.h>
#include <malloc.h>
#include <pthread.h>
#include <termios.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "behave/core/behaviour_set.hpp"
#include "behave/core/config.hpp"
#include "behave/core/install_layout.hpp"
#include "behave/io/daemon.hpp"
#include "behave/io/fatal_signals.hpp"
#include "behave/io/log.hpp"
#include "behave/oi/commands.hpp"

namespace {

speed_t termios_speed(int baud) {
  switch (baud) {
    case 19200:
      return B19200;
    case 57600:
      return B57600;
    default:
      return B115200;
  }
}

// --safe-stop: zero drive, Start, Stop, written to the device directly (ExecStopPost).
int safe_stop(const std::string& device, int baud) {
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    std::cerr << "behaved: --safe-stop: cannot open " << device << ": " << std::strerror(errno)
              << '\n';
    return 1;
  }
  termios raw{};
  if (::tcgetattr(fd, &raw) == 0) {
    ::cfmakeraw(&raw);
    ::cfsetspeed(&raw, termios_speed(baud));
    ::tcsetattr(fd, TCSANOW, &raw);
  }
  int failures = 0;
  for (const auto& command : {behave::oi::encode_drive_direct(behave::DriveCommand::stop()),
                              behave::oi::encode_start(), behave::oi::encode_stop()}) {
    failures += ::write(fd, command.data(), command.size()) != static_cast<ssize_t>(command.size());
  }
  ::tcdrain(fd);
  ::close(fd);
  return failures == 0 ? 0 : 1;
}

}  // namespace

static int run_main(int argc, char** argv) {
  CLI::App app{"behaved: behaviour-based control daemon for the iRobot Create 2"};
  const auto layout = behave::core::this_install_layout();
  std::string config_path = layout.config_file.string(), device, socket, plugin_dir,
              safe_stop_device;
  std::string check_path, trace_frames;
  bool version = false, debug = false;
  app.add_option("--config", config_path, "configuration file")->capture_default_str();
  app.add_option("--device", device, "serial device (overrides robot.device)");
  app.add_option("--socket", socket, "API socket path (overrides socket.path)");
  app.add_option("--plugin-dir", plugin_dir,
                 "where plugins are found by name: a directory, or several separated by ':', "
                 "first match wins (overrides plugins.dir)");
  auto* check = app.add_option("--check-config", check_path,
                               "validate the configuration (FILE, else --config's) and its "
                               "plugins, then exit")
                    ->expected(0, 1)
                    ->type_name("[FILE]");
  auto* safe_stop_option =
      app.add_option("--safe-stop", safe_stop_device,
                     "write the stop sequence to the robot (DEVICE, else --device, else "
                     "robot.device, at robot.baud) and exit")
          ->expected(0, 1)
          ->type_name("[DEVICE]");
  app.add_option("--trace-frames", trace_frames,
                 "write a digest of every frame taken from the robot to FILE (diagnostics: "
                 "compare with behave-sim serve --trace-frames)")
      ->type_name("FILE");
  app.add_flag("--version", version, "print the version and exit");
  app.add_flag("--debug", debug, "log debug messages");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // CLI11's own codes start at 100; usage errors are 2
  }
  if (version) {
    std::cout << "behaved " << BEHAVE_VERSION << " (plugin SDK ABI " << behave::sdk_abi_version
              << ")\n";
    return 0;
  }
  if (safe_stop_option->count() > 0) {
    // The stop must go out even if the config cannot be read: then the defaults.
    auto config = behave::core::load_config(config_path);
    if (!config) std::cerr << "behaved: --safe-stop: " << config.error() << "; using defaults\n";
    const behave::core::Config settings = config ? *config : behave::core::Config{};
    const std::string target = !safe_stop_device.empty() ? safe_stop_device
                               : !device.empty()         ? device
                                                         : settings.device;
    return safe_stop(target, settings.baud);
  }

  const bool check_only = check->count() > 0;
  if (check_only && !check_path.empty()) config_path = check_path;
  behave::io::init_logging(debug);
  auto config = behave::core::load_config(config_path);
  if (!config) {
    spdlog::error("{}", config.error());
    return 1;
  }
  if (!device.empty()) config->device = device;
  if (!socket.empty()) config->socket_path = socket;
  if (!plugin_dir.empty()) config->plugin_dir = plugin_dir;
  behave::io::Daemon daemon(
      std::move(*config), {config_path, layout.plugin_path, plugin_dir, check_only, trace_frames});
  if (const auto status = daemon.init(); !status) {
    spdlog::error("{}", status.error());
    return 1;
  }
  if (check_only) {
    spdlog::info("{}: configuration and plugins are valid", config_path);
    return 0;
  }
  return daemon.run();
}

// Before any thread exists: one malloc arena (a thread's own arena reserves 64 MiB of address
// space, which mlockall would have to count) and a 1 MiB default stack for threads behaved
// does not create itself (the logging thread's).
void set_process_defaults() {
  ::mallopt(M_ARENA_MAX, 1);
  pthread_attr_t attr;
  ::pthread_attr_init(&attr);
  ::pthread_attr_setstacksize(&attr, 1 << 20);
  ::pthread_setattr_default_np(&attr);
  ::pthread_attr_destroy(&attr);
}

int main(int argc, char** argv) {
  set_process_defaults();
  behave::io::install_exit_guard();  // a plugin's exit(), even in configure, is not ours
  try {
    const int code = run_main(argc, argv);
    behave::io::request_exit();
    return code;
  } catch (const std::exception& e) {
    behave::io::write_fatal_stop();
    behave::io::request_exit();
    std::cerr << "behaved: " << e.what() << '\n';
    return 1;
  }
}
