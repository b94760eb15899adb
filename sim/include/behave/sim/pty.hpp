// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A pseudo-terminal whose slave end stands in for the robot's serial device, reached at a
// stable link path (like /dev/ttyUSB0) that survives an unplug and replug.
#include <string>

#include "behave/result.hpp"

namespace behave::sim {

class Pty {
 public:
  Pty() = default;
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  Pty(Pty&& other) noexcept;
  Pty& operator=(Pty&& other) noexcept;
  ~Pty();

  // Creates the pty in raw mode and links its slave end to `link_path`.
  static Result<Pty> open(const std::string& link_path);
  void close();  // the cable is pulled: the link goes, the slave's readers see EOF/EIO

  int master_fd() const { return master_; }
  int slave_fd() const { return slave_; }  // held open, so the line settings persist
  bool is_open() const { return master_ >= 0; }
  const std::string& slave_path() const { return slave_path_; }

 private:
  int master_ = -1;
  int slave_ = -1;  // held open so writes never fail while no client is attached
  std::string link_path_;
  std::string slave_path_;
};

}  // namespace behave::sim
