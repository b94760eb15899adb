#include "behave/io/supervisor.hpp"

#include "behave/io/log.hpp"
#include "behave/oi/commands.hpp"

namespace behave::io {

Supervisor::Supervisor(asio::io_context& io, SupervisorSettings settings, const ControlLoop& loop,
                       const core::Controller& controller, SerialLink& link,
                       const std::vector<std::string>& names)
    : timer_(io),
      settings_(settings),
      loop_(loop),
      controller_(controller),
      link_(link),
      names_(names) {}

void Supervisor::start() {
  arm();
}

void Supervisor::arm() {
  timer_.expires_after(settings_.period / 2);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) return;
    check();
    arm();
  });
}

void Supervisor::check() {
  const auto heartbeat = loop_.heartbeat();
  if (heartbeat.count() == 0) return;  // not ticked yet
  // A tick is due every period; one that has not finished `margin` periods after that is
  // overdue, whatever it is doing.
  const auto since = Clock::now().time_since_epoch() - heartbeat;
  const bool overdue = since > settings_.period * (1 + settings_.margin_periods);
  if (!overdue) {
    if (stalled_) spdlog::warn("control thread ticking again after a stall in '{}'", stalled_in_);
    stalled_ = false;
    return;
  }
  // Whole, at once, and again while it lasts (a lost byte must not leave the wheels turning).
  link_.send(oi::encode_drive_direct(DriveCommand::stop()));
  ++stops_written_;
  if (since > settings_.stuck_limit && settings_.on_stuck && !gave_up_) {
    gave_up_ = true;
    settings_.on_stuck(controller_.stepping());
  }
  if (stalled_) return;
  stalled_ = true;
  const int in = controller_.stepping();
  stalled_in_ = in >= 0 && static_cast<std::size_t>(in) < names_.size()
                    ? names_[static_cast<std::size_t>(in)]
                    : "";
  spdlog::error("control thread stalled{}{}: no tick for {} ms; the robot is stopped",
                stalled_in_.empty() ? "" : " in behaviour ", stalled_in_,
                std::chrono::duration_cast<std::chrono::milliseconds>(since).count());
}

}  // namespace behave::io
