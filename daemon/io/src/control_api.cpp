// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/control_api.hpp"

#include <algorithm>

#include "behave/io/status_json.hpp"

namespace behave::io {

using nlohmann::json;

ControlApi::ControlApi(asio::io_context& io, LoopChannels& channels, ApiSources sources,
                       std::chrono::milliseconds answer_within)
    : channels_(channels),
      sources_(std::move(sources)),
      answer_within_(answer_within),
      expiry_(io) {}

json ControlApi::status() {
  if (sources_.refresh) sources_.refresh();
  const ControlWord word = sources_.control ? sources_.control() : ControlWord{};
  return status_json(sources_.status, sources_.names, sources_.link, word);
}

std::shared_ptr<const std::string> ControlApi::status_line() {
  if (sources_.refresh) sources_.refresh();
  ControlWord word = sources_.control ? sources_.control() : ControlWord{};
  const auto& snapshot = sources_.status;
  const bool same = cached_.line && cached_.ticks == snapshot.stats.ticks &&
                    cached_.at == snapshot.at && cached_.link == sources_.link &&
                    cached_.control == word;
  if (same) return cached_.line;
  const auto j = status_json(snapshot, sources_.names, sources_.link, word);
  cached_ = {snapshot.stats.ticks, snapshot.at, sources_.link, std::move(word),
             std::make_shared<const std::string>(json_line(j))};
  return cached_.line;
}

json ControlApi::stats() {
  return sources_.stats();
}

void ControlApi::change(const core::ApiRequest& r, ChangeDone done) {
  if (sources_.asked) sources_.asked(r);
  if (r.kind == core::ApiRequest::Kind::reload) {
    sources_.reload(std::move(done));
    return;
  }
  auto request = core::to_control_request(r, sources_.names);
  if (!request) {
    done({request.error()});
    return;
  }
  submit(*request, std::move(done));
}

void ControlApi::submit(core::ControlRequest request, ChangeDone done) {
  request.ticket = next_ticket_++;
  if (next_ticket_ == 0) next_ticket_ = 1;
  if (!channels_.requests.push(request)) {
    done({"the control thread is busy; try again"});
    return;
  }
  pending_[request.ticket] = {std::move(done), Clock::now()};
  arm_expiry();
}

std::string ControlApi::refusal_text(const core::RequestReply& reply) const {
  std::string text(core::explain(reply.refusal));
  if (reply.refusal == core::Refusal::not_manual)
    text += " (mode is " + std::string(core::name(reply.mode)) + ")";
  return text;
}

json ControlApi::state_of(const core::RequestReply& reply) const {
  json state{{"mode", std::string(core::name(reply.mode))}};
  if (reply.behaviour >= 0 && static_cast<std::size_t>(reply.behaviour) < sources_.names.size()) {
    state["behaviour"] = sources_.names[static_cast<std::size_t>(reply.behaviour)];
    state["enabled"] = reply.enabled;
  }
  return state;
}

void ControlApi::answer(const core::ReplyList& replies) {
  for (const auto& reply : replies) {
    const auto it = pending_.find(reply.ticket);
    if (it == pending_.end()) continue;  // already refused as unanswered
    auto done = std::move(it->second.done);
    pending_.erase(it);
    if (reply.refusal != core::Refusal::none) {
      done({refusal_text(reply)});
    } else {
      done({"", state_of(reply)});
    }
  }
}

void ControlApi::arm_expiry() {
  if (expiry_armed_ || pending_.empty()) return;
  expiry_armed_ = true;
  expiry_.expires_after(answer_within_ / 4);
  expiry_.async_wait([this](const boost::system::error_code& ec) {
    expiry_armed_ = false;
    if (ec) return;
    expire();
    arm_expiry();
  });
}

void ControlApi::expire() {
  const auto now = Clock::now();
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (now - it->second.asked < answer_within_) {
      ++it;
      continue;
    }
    auto done = std::move(it->second.done);
    it = pending_.erase(it);
    done({"the control thread did not answer within " + std::to_string(answer_within_.count()) +
          " ms"});
  }
}

}  // namespace behave::io
