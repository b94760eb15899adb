// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The API's STATUS and STATS objects, built on the I/O thread from the control thread's
// snapshot (values only cross threads; strings are made here).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "behave/io/api_server.hpp"
#include "behave/io/control_loop.hpp"
#include "behave/io/serial_link.hpp"

namespace behave::io {

// The supervisor's word on the control thread; while it is stalled, newer than the snapshot.
struct ControlWord {
  bool stalled = false;
  std::string stalled_in;  // the behaviour step it was stuck in; empty if between steps
  bool operator==(const ControlWord&) const = default;
};

nlohmann::json sensors_json(const SensorFrame& frame);
// While the control thread is stalled the supervisor's word is newer than the snapshot: the
// robot is stopped and the sensors are not being acted on.
nlohmann::json status_json(const StatusSnapshot& status, const std::vector<std::string>& names,
                           LinkState link, const ControlWord& control);
nlohmann::json stats_json(const StatusSnapshot& status, const std::vector<std::string>& names,
                          const LinkCounters& link, const ApiCounters& api,
                          const core::Histogram& sense_to_act);
nlohmann::json histogram_json(const core::Histogram& h);
std::string_view name(LinkState state);

}  // namespace behave::io
