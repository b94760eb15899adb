// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/quarantine_store.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace behave::core {
namespace {

nlohmann::json to_json(const QuarantineRecord& r) {
  return {{"behaviour", r.behaviour},
          {"plugin", r.plugin_path},
          {"device", r.identity.device},
          {"inode", r.identity.inode},
          {"size_bytes", r.identity.size_bytes},
          {"modified_ns", r.identity.modified_ns},
          {"reason", r.reason}};
}

QuarantineRecord from_json(const nlohmann::json& j) {
  QuarantineRecord r;
  r.behaviour = j.at("behaviour").get<std::string>();
  r.plugin_path = j.at("plugin").get<std::string>();
  r.identity.device = j.at("device").get<std::uint64_t>();
  r.identity.inode = j.at("inode").get<std::uint64_t>();
  r.identity.size_bytes = j.at("size_bytes").get<std::int64_t>();
  r.identity.modified_ns = j.at("modified_ns").get<std::int64_t>();
  r.reason = j.at("reason").get<std::string>();
  return r;
}

Error errno_error(const std::string& what, const std::filesystem::path& path) {
  return Error{what + " " + path.string() + ": " + std::strerror(errno)};
}

}  // namespace

Result<std::filesystem::path> prepare_state_dir(const std::string& configured) {
  std::filesystem::path dir = configured;
  if (dir.empty()) {
    const char* systemd = std::getenv("STATE_DIRECTORY");
    dir = systemd && *systemd ? std::string(systemd)
                              : "/tmp/behaved-state-" + std::to_string(::getuid());
  }
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST)
    return errno_error("cannot create the state directory", dir);
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0) return errno_error("cannot read the state directory", dir);
  if (!S_ISDIR(st.st_mode) || st.st_uid != ::geteuid())
    return Error{"the state directory " + dir.string() + " is not a directory of this user's own"};
  return dir;
}

Result<std::vector<QuarantineRecord>> QuarantineStore::load() const {
  std::ifstream in(file_);
  if (!in) return std::vector<QuarantineRecord>{};
  try {
    const auto j = nlohmann::json::parse(in);
    std::vector<QuarantineRecord> out;
    for (const auto& r : j.at("quarantined"))
      out.push_back(from_json(r));
    return out;
  } catch (const std::exception& e) {
    return Error{file_.string() + ": not a quarantine record: " + e.what()};
  }
}

Status QuarantineStore::save(const std::vector<QuarantineRecord>& records) const {
  nlohmann::json j{{"quarantined", nlohmann::json::array()}};
  for (const auto& r : records)
    j["quarantined"].push_back(to_json(r));
  const std::string text = j.dump(2) + "\n";
  const auto temporary = std::filesystem::path(file_.string() + ".new");
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return errno_error("cannot write", temporary);
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!written || !synced) return errno_error("cannot write", temporary);
  if (::rename(temporary.c_str(), file_.c_str()) != 0) return errno_error("cannot replace", file_);
  return {};
}

std::vector<QuarantineRecord> apply_quarantines(const std::vector<QuarantineRecord>& records,
                                                std::vector<GuardedBehaviour>& behaviours) {
  std::vector<QuarantineRecord> kept;
  for (const auto& record : records) {
    const auto same_name = [&](const GuardedBehaviour& b) { return b.name() == record.behaviour; };
    const auto it = std::find_if(behaviours.begin(), behaviours.end(), same_name);
    if (it == behaviours.end()) {
      kept.push_back(record);  // not in this set: it still applies if it comes back
      continue;
    }
    if (it->plugin().path() != record.plugin_path || !(it->plugin().identity() == record.identity))
      continue;  // another file: not the plugin that stuck
    it->quarantine(record.reason);
    kept.push_back(record);
  }
  return kept;
}

}  // namespace behave::core
