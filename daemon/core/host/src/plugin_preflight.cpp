#include "behave/core/plugin_preflight.hpp"

#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "behave/core/plugin_loader.hpp"

namespace behave::core {

Status preflight_plugin(const std::string& plugin, const std::string& plugin_dir) {
  const std::string path = resolve_plugin_path(plugin, plugin_dir);
  const pid_t child = ::fork();
  if (child < 0) return {};  // cannot check first: the load itself still reports what it can
  if (child == 0) {
    // The loader's own errors (no file, wrong ABI, null create) are the parent's to report.
    [[maybe_unused]] const auto loaded = load_plugin(plugin, plugin_dir);
    ::_exit(0);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  if (WIFSIGNALED(status)) {
    const int signo = WTERMSIG(status);
    return Error{"plugin '" + plugin + "': loading " + path + " ended the process with " +
                 ::strsignal(signo) +
                 (signo == SIGABRT ? " (a static initialiser threw, or it called abort)" : "")};
  }
  return Error{"plugin '" + plugin + "': loading " + path + " called exit(" +
               std::to_string(WEXITSTATUS(status)) + ")"};
}

}  // namespace behave::core
