// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/plugin_loader.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/sendfile.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>

#include <exception>
#include <filesystem>

namespace behave::core {
namespace {

// What dlopen(path) gives is whatever was first loaded under that name, for as long as it
// stays loaded, and a C++ plugin often stays loaded for good (STB_GNU_UNIQUE symbols make
// dlclose a no-op). So the loader remembers which file each path held when it was opened;
// a path whose file has changed since is loaded from a private copy instead.
struct Residents {
  std::mutex lock;
  std::map<std::string, FileIdentity> by_path;
};
Residents& residents() {
  static Residents r;
  return r;
}

// True if dlopen(path) would give the file that is there now (or nothing is loaded yet).
bool resident_is_current(const std::string& path, const FileIdentity& now) {
  auto& r = residents();
  std::lock_guard guard(r.lock);
  const auto [it, inserted] = r.by_path.try_emplace(path, now);
  return inserted || it->second == now;
}

struct OpenedLibrary {
  void* handle = nullptr;
  int copy_fd = -1;  // the private copy's memfd, kept open while the library is loaded
  std::string error;
};

// A copy in memory (memfd): its /proc/self/fd name is unique while the fd stays open.
OpenedLibrary open_private_copy(const std::string& path) {
  const int in = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) return {nullptr, -1, std::strerror(errno)};
  struct stat st {};
  ::fstat(in, &st);
  const int copy = ::memfd_create("behave-plugin", MFD_CLOEXEC);
  bool copied = copy >= 0;
  for (off_t offset = 0; copied && offset < st.st_size;) {
    const auto n = ::sendfile(copy, in, &offset, static_cast<std::size_t>(st.st_size - offset));
    copied = n > 0;
  }
  const int saved_errno = errno;
  ::close(in);
  if (!copied) {
    if (copy >= 0) ::close(copy);
    return {nullptr, -1, std::string("cannot copy it: ") + std::strerror(saved_errno)};
  }
  const std::string name = "/proc/self/fd/" + std::to_string(copy);
  void* handle = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    std::string error = ::dlerror();
    ::close(copy);
    return {nullptr, -1, error};
  }
  return {handle, copy, {}};
}

OpenedLibrary open_library(const std::string& path, const std::optional<FileIdentity>& now) {
  if (!now || resident_is_current(path, *now)) {
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    return {handle, -1, handle ? std::string() : std::string(::dlerror())};
  }
  return open_private_copy(path);
}

}  // namespace

std::string resolve_plugin_path(const std::string& plugin, const std::string& plugin_path) {
  if (plugin.find('/') != std::string::npos) return plugin;
  std::string looked;
  std::size_t begin = 0;
  while (begin <= plugin_path.size()) {
    const auto end = std::min(plugin_path.find(':', begin), plugin_path.size());
    const auto dir = plugin_path.substr(begin, end - begin);
    begin = end + 1;
    if (dir.empty() && plugin_path.size() > 0) continue;
    const auto candidate = (std::filesystem::path(dir) / (plugin + ".so")).string();
    std::error_code ec;
    if (std::filesystem::exists(candidate, ec)) return candidate;
    looked += (looked.empty() ? "" : ", ") + candidate;
  }
  return looked;
}

std::optional<FileIdentity> file_identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileIdentity{
      static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino),
      static_cast<std::int64_t>(st.st_size),
      static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec};
}

Result<LoadedPlugin> load_plugin(const std::string& plugin, const std::string& plugin_path) {
  const std::string path = resolve_plugin_path(plugin, plugin_path);
  if (!std::filesystem::exists(path)) {
    return Error{"plugin '" + plugin + "': no such file " + path};
  }
  // (A static initialiser that throws ends the process from inside dlopen: preflight_plugin
  // finds that in a child first.)
  const auto identity = file_identity(path);
  const auto opened = open_library(path, identity);
  if (!opened.handle)
    return Error{"plugin '" + plugin + "': cannot load " + path + ": " + opened.error};
  void* raw = opened.handle;
  std::shared_ptr<void> library(raw, [fd = opened.copy_fd](void* handle) {
    ::dlclose(handle);
    if (fd >= 0) ::close(fd);
  });
  using Entry = const PluginDescriptor* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(raw, plugin_entry_symbol));
  if (!entry) {
    return Error{"plugin '" + plugin + "': " + path + " exports no " + plugin_entry_symbol +
                 "() (is it a behave plugin? see BEHAVE_PLUGIN)"};
  }
  const PluginDescriptor* descriptor = entry();
  if (!descriptor) return Error{"plugin '" + plugin + "': its descriptor is null"};
  if (descriptor->abi_version != sdk_abi_version) {
    return Error{"plugin '" + plugin + "': " + path + " was built for behave SDK ABI " +
                 std::to_string(descriptor->abi_version) + ", this daemon has ABI " +
                 std::to_string(sdk_abi_version) + "; rebuild the plugin against this SDK"};
  }
  if (!descriptor->create || !descriptor->destroy)
    return Error{"plugin '" + plugin + "': " + path + ": its descriptor has no create/destroy"};
  Behaviour* instance = nullptr;
  try {
    instance = descriptor->create();
  } catch (const std::exception& e) {
    return Error{"plugin '" + plugin + "': " + path + ": create() threw: " + e.what()};
  } catch (...) {
    return Error{"plugin '" + plugin + "': " + path + ": create() threw a non-exception"};
  }
  if (!instance) return Error{"plugin '" + plugin + "': " + path + ": create() returned null"};
  LoadedPlugin loaded(std::move(library), descriptor, instance);
  loaded.set_path(path);
  if (identity) loaded.set_identity(*identity);
  return loaded;
}

}  // namespace behave::core
