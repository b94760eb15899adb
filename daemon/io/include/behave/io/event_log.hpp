// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Says what happened: each tick's events and the link's changes, as log lines, EVENT
// messages to watchers and the systemd STATUS line. Text is made here, on the I/O thread.
#include <string>
#include <vector>

#include "behave/core/controller.hpp"
#include "behave/io/api_server.hpp"
#include "behave/io/control_loop.hpp"
#include "behave/io/notify.hpp"
#include "behave/io/serial_link.hpp"

namespace behave::io {

class EventLog {
 public:
  EventLog(ApiServer& api, Notifier& notifier, const std::vector<std::string>& names)
      : api_(api), notifier_(notifier), names_(names) {}

  void tick(const core::ControlOutput& out, const StatusSnapshot& status);
  void link(LinkState state, const std::string& why);

 private:
  std::string behaviour_name(int index) const;

  ApiServer& api_;
  Notifier& notifier_;
  const std::vector<std::string>& names_;
  bool link_up_ = false;
  std::string last_link_error_;
};

}  // namespace behave::io
