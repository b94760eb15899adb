// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The API backend: status and stats from the control thread's snapshot, and changes carried
// to the control thread with a ticket. Each change is answered from the control thread's
// reply, after the tick that applied or refused it, so a status after an OK shows it.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "behave/io/api_server.hpp"
#include "behave/io/asio.hpp"
#include "behave/io/control_loop.hpp"
#include "behave/io/serial_link.hpp"
#include "behave/io/status_json.hpp"

namespace behave::io {

// What the backend reads; owned by the daemon, updated on the I/O thread.
struct ApiSources {
  const StatusSnapshot& status;
  const std::vector<std::string>& names;  // behaviour names in priority order
  const LinkState& link;
  std::function<nlohmann::json()> stats;
  std::function<void(ChangeDone)> reload;  // answers once the new set runs, or refuses
  std::function<ControlWord()> control;    // the supervisor's word
  // Takes the newest status snapshot into `status`: the control thread writes a tick's
  // commands to the robot before the I/O thread drains its output, so without this a
  // status asked for in between would show the tick before what is on the wire.
  std::function<void()> refresh;
  // For recordings: the meta record's fields, and each change as it is asked for.
  std::function<nlohmann::json()> recording_meta = nullptr;
  std::function<void(const core::ApiRequest&)> asked = nullptr;
};

class ControlApi : public ApiBackend {
 public:
  // A change the control thread has not answered in `answer_within` is refused (it is stuck).
  ControlApi(asio::io_context& io, LoopChannels& channels, ApiSources sources,
             std::chrono::milliseconds answer_within = std::chrono::milliseconds(1000));

  nlohmann::json status() override;
  // Built once per snapshot (and link state, and the supervisor's word), then shared.
  std::shared_ptr<const std::string> status_line() override;
  nlohmann::json stats() override;
  void change(const core::ApiRequest& request, ChangeDone done) override;
  nlohmann::json recording_meta() override {
    return sources_.recording_meta ? sources_.recording_meta() : nlohmann::json::object();
  }

  // The control thread's replies of one tick, taken after its status snapshot.
  void answer(const core::ReplyList& replies);
  std::size_t pending() const { return pending_.size(); }

 private:
  struct Pending {
    ChangeDone done;
    Clock::time_point asked;
  };
  void submit(core::ControlRequest request, ChangeDone done);
  void arm_expiry();
  void expire();
  nlohmann::json state_of(const core::RequestReply& reply) const;
  std::string refusal_text(const core::RequestReply& reply) const;

  LoopChannels& channels_;
  ApiSources sources_;
  std::chrono::milliseconds answer_within_;
  asio::steady_timer expiry_;
  bool expiry_armed_ = false;
  std::map<std::uint32_t, Pending> pending_;
  std::uint32_t next_ticket_ = 1;
  struct CachedStatus {
    std::uint64_t ticks = 0;
    TimePoint at{};
    LinkState link = LinkState::closed;
    ControlWord control;
    std::shared_ptr<const std::string> line;
  } cached_;
};

}  // namespace behave::io
