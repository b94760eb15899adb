// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/reload_worker.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>

#include "behave/core/behaviour_set.hpp"

extern char** environ;

namespace behave::io {
namespace {

constexpr std::size_t worker_stack_bytes = 2 << 20;

// The last non-empty line of a process's stderr, without journald's "<N>" prefix.
std::string last_line(const std::string& text) {
  auto end = text.find_last_not_of("\n");
  if (end == std::string::npos) return "";
  const auto start = text.rfind('\n', end);
  std::string line = text.substr(start == std::string::npos ? 0 : start + 1,
                                 end - (start == std::string::npos ? 0 : start + 1) + 1);
  if (line.size() > 3 && line[0] == '<' && line[2] == '>') line.erase(0, 3);
  return line;
}

// Reads `fd` to its end or until `deadline`; false on timeout.
bool read_all(int fd, std::string& out, std::chrono::steady_clock::time_point deadline) {
  char buffer[4096];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return false;
    const auto n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    if (out.size() < 64 * 1024) out.append(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace

Status run_config_check(const ReloadSettings& s) {
  std::vector<std::string> args{s.check_program, "--check-config", s.config_path};
  if (!s.plugin_dir_override.empty()) {
    args.emplace_back("--plugin-dir");
    args.push_back(s.plugin_dir_override);
  }
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    return Error{std::string("cannot check the config: pipe: ") + std::strerror(errno)};
  posix_spawn_file_actions_t actions;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  ::posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t child = -1;
  const int rc =
      ::posix_spawn(&child, s.check_program.c_str(), &actions, nullptr, argv.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (rc != 0) {
    ::close(pipe_fds[0]);
    return Error{"cannot check the config: cannot run " + s.check_program + ": " +
                 std::strerror(rc)};
  }
  std::string errors;
  const bool finished =
      read_all(pipe_fds[0], errors, std::chrono::steady_clock::now() + s.check_timeout);
  ::close(pipe_fds[0]);
  if (!finished) ::kill(child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!finished) {
    return Error{"the check of the new config did not finish in " +
                 std::to_string(s.check_timeout.count()) +
                 " ms (a plugin that never returns from loading or configure?)"};
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  const std::string why = last_line(errors);
  if (WIFSIGNALED(status)) {
    return Error{"the check of the new config died of " +
                 std::string(::strsignal(WTERMSIG(status))) + (why.empty() ? "" : ": " + why)};
  }
  return Error{why.empty() ? "the check of the new config failed (status " +
                                 std::to_string(WEXITSTATUS(status)) + ")"
                           : why};
}

ReloadWorker::ReloadWorker(asio::io_context& io, ReloadSettings settings)
    : io_(io), settings_(std::move(settings)) {}

ReloadWorker::~ReloadWorker() {
  // A worker still in a plugin's configure cannot be waited for; the daemon exits without
  // destroying it (Daemon::shutdown).
  if (busy_.load()) thread_.detach();
}

bool ReloadWorker::start(std::function<void(PreparedReload)> done) {
  if (busy_.exchange(true)) return false;
  auto finish = std::make_shared<std::function<void(PreparedReload)>>(std::move(done));
  const auto started = thread_.start(
      [this, finish] {
        auto prepared = std::make_shared<PreparedReload>(prepare());
        asio::post(io_, [this, finish, prepared] {
          thread_.join();  // it has nothing left to do but return
          busy_.store(false);
          (*finish)(std::move(*prepared));
        });
      },
      worker_stack_bytes, "behaved-reload");
  if (!started) {
    busy_.store(false);
    auto failed = std::make_shared<PreparedReload>();
    failed->error = started.error();
    asio::post(io_, [finish, failed] { (*finish)(std::move(*failed)); });
  }
  return true;
}

PreparedReload ReloadWorker::prepare() const {
  PreparedReload out;
  if (const auto checked = run_config_check(settings_); !checked) {
    out.error = checked.error();
    return out;
  }
  auto config = core::load_config(settings_.config_path);
  if (!config) {
    out.error = config.error();
    return out;
  }
  if (!settings_.plugin_dir_override.empty()) config->plugin_dir = settings_.plugin_dir_override;
  auto behaviours = core::build_behaviours(*config, settings_.default_plugin_dir);
  if (!behaviours) {
    out.error = behaviours.error();
    return out;
  }
  out.config = std::move(*config);
  out.behaviours = std::move(*behaviours);
  return out;
}

}  // namespace behave::io
