// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// behavectl record: the daemon's recording stream (REC lines) appended to a file, as gpspipe
// -R does for gpsd. The file is written by the user who runs behavectl, wherever they may
// write; the daemon writes no file for it.
#include <atomic>
#include <string>

#include "client.hpp"

namespace behave::cli {

struct RecordOptions {
  std::string path;
  double duration_s = 0.0;  // 0: until interrupted
  bool quiet = false;
};

// Exit codes as behavectl's: 0 done, 1 failed, 3 the daemon went away.
int record(Client& client, const RecordOptions& options, const std::atomic<bool>& interrupted);

}  // namespace behave::cli
