// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Quarantines that outlive the process. A behaviour whose step was stuck past the hard
// limit ends the daemon (the robot stopped first); systemd restarts it, and the record
// keeps that behaviour quarantined in the new process, until its plugin file changes or the
// user enables it again. One small JSON file in the state directory, written whole.
#include <filesystem>
#include <string>
#include <vector>

#include "behave/core/guarded_behaviour.hpp"
#include "behave/result.hpp"

namespace behave::core {

struct QuarantineRecord {
  std::string behaviour;    // its configured name
  std::string plugin_path;  // the file it was loaded from
  FileIdentity identity;    // that file, when it was loaded
  std::string reason;
  bool operator==(const QuarantineRecord&) const = default;
};

// The state directory: `configured`, else $STATE_DIRECTORY (systemd's StateDirectory=),
// else /tmp/behaved-state-UID. Created 0700; an existing one must be this user's own
// directory (not a link), or another local user could plant or remove records.
Result<std::filesystem::path> prepare_state_dir(const std::string& configured);

class QuarantineStore {
 public:
  explicit QuarantineStore(std::filesystem::path file) : file_(std::move(file)) {}

  // What the file holds; a missing file holds nothing, an unreadable one is an error.
  Result<std::vector<QuarantineRecord>> load() const;
  // Replaces the file (write, fsync, rename: a crash leaves the old or the new one).
  Status save(const std::vector<QuarantineRecord>& records) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

// Quarantines, in `behaviours`, each one a record names with the same plugin file as now
// loaded; returns the records that still apply: a changed plugin file drops its record, and
// a behaviour not in this set keeps its record for when it comes back.
std::vector<QuarantineRecord> apply_quarantines(const std::vector<QuarantineRecord>& records,
                                                std::vector<GuardedBehaviour>& behaviours);

}  // namespace behave::core
