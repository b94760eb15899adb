// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/plugin_preflight.hpp"

#include <fcntl.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "behave/core/guarded_behaviour.hpp"
#include "behave/core/plugin_loader.hpp"

namespace behave::core {
namespace {

constexpr char loaded_mark = 'L', configured_mark = 'C';

// In the child: the marks say how far it got. Errors the loader or configure report are
// the parent's to report, from its own attempt.
[[noreturn]] void try_in_child(const BehaviourConfig& b, const std::string& plugin_dir, int marks) {
  auto loaded = load_plugin(b.plugin, plugin_dir);
  if (!loaded) ::_exit(0);
  [[maybe_unused]] auto n = ::write(marks, &loaded_mark, 1);
  GuardedBehaviour guarded(b.name, std::move(*loaded), GuardPolicy{}, b.enabled, b.preempts_manual);
  [[maybe_unused]] const auto configured = guarded.configure(b.params);
  n = ::write(marks, &configured_mark, 1);
  ::_exit(0);
}

// The last mark the child wrote before it ended (0: none).
char last_mark(int marks) {
  char mark = 0, got = 0;
  while (true) {
    const auto n = ::read(marks, &got, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return mark;
    mark = got;
  }
}

}  // namespace

Status preflight_plugin(const BehaviourConfig& b, const std::string& plugin_dir) {
  const std::string path = resolve_plugin_path(b.plugin, plugin_dir);
  int marks[2];
  if (::pipe2(marks, O_CLOEXEC) != 0) return {};  // the load itself still reports what it can
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(marks[0]);
    ::close(marks[1]);
    return {};
  }
  if (child == 0) {
    ::close(marks[0]);
    try_in_child(b, plugin_dir, marks[1]);
  }
  ::close(marks[1]);
  const char mark = last_mark(marks[0]);
  ::close(marks[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && mark != loaded_mark) return {};
  const std::string stage =
      mark == loaded_mark ? "its configure, in " + path + "," : "loading " + path;
  const std::string who = "plugin '" + b.plugin + "': " + stage;
  if (WIFSIGNALED(status)) {
    const int signo = WTERMSIG(status);
    return Error{who + " ended the process with " + ::strsignal(signo) +
                 (signo == SIGABRT && mark != loaded_mark
                      ? " (a static initialiser threw, or it called abort)"
                      : "")};
  }
  return Error{who + " called exit() or quick_exit(): a plugin must not end the daemon"};
}

}  // namespace behave::core
