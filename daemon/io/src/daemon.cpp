#include "behave/io/daemon.hpp"

#include <sys/eventfd.h>
#include <time.h>

#include <random>

#include "behave/core/behaviour_set.hpp"
#include "behave/io/fatal_signals.hpp"
#include "behave/io/log.hpp"
#include "behave/io/status_json.hpp"
#include "behave/socket_path.hpp"

namespace behave::io {
namespace {

using namespace std::chrono_literals;

std::chrono::nanoseconds monotonic_now() {
  return Clock::now().time_since_epoch();
}

// Step budgets are measured in the control thread's CPU time: a step preempted by the
// scheduler is not the plugin's fault and must not count towards its quarantine.
std::chrono::nanoseconds thread_cpu_now() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return std::chrono::seconds(t.tv_sec) + std::chrono::nanoseconds(t.tv_nsec);
}

template <class Rep, class Period>
std::chrono::milliseconds ms(std::chrono::duration<Rep, Period> d) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(d);
}

std::chrono::milliseconds ms_from(double value) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(value));
}

std::uint64_t seed_from(std::int64_t configured) {
  if (configured != 0) return static_cast<std::uint64_t>(configured);
  return std::random_device{}();
}

// Zero drive, Start (Passive), Stop (Off): what the robot is left with.
std::vector<oi::Bytes> stop_sequence() {
  return {oi::encode_drive_direct(DriveCommand::stop()), oi::encode_start(), oi::encode_stop()};
}

}  // namespace

Daemon::Daemon(core::Config config, DaemonOptions options)
    : config_(std::move(config)), options_(std::move(options)), wake_(io_) {}

Daemon::~Daemon() {
  if (loop_) loop_->stop();
  delete channels_.next_set.exchange(nullptr);
  delete channels_.retired_set.exchange(nullptr);
}

Status Daemon::init() {
  auto behaviours = core::build_behaviours(config_, options_.plugin_dir);
  if (!behaviours) return Error{behaviours.error()};
  for (const auto& b : config_.behaviours)
    names_.push_back(b.name);
  const auto seed = seed_from(config_.seed);
  controller_ = std::make_unique<core::Controller>(core::controller_config(config_, seed),
                                                   std::move(*behaviours), thread_cpu_now);
  spdlog::info("{} behaviours loaded from {}; seed {}", names_.size(),
               config_.plugin_dir.empty() ? options_.plugin_dir : config_.plugin_dir, seed);
  return {};
}

std::string Daemon::behaviour_name(int index) const {
  return index >= 0 && static_cast<std::size_t>(index) < names_.size()
             ? names_[static_cast<std::size_t>(index)]
             : "none";
}

int Daemon::run() {
  const int wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  channels_.wake_io_fd = wake_fd;
  wake_.assign(wake_fd);

  LinkSettings link;
  link.device = config_.device;
  link.baud = static_cast<unsigned>(config_.baud);
  link.stream_packets = config_.stream_packets;
  link.set_latency_timer = config_.set_latency_timer;
  link.stream_timeout = ms_from(config_.stream_timeout_ms);
  link.stream_retries = config_.stream_retries;
  link.reconnect_max = ms_from(config_.reconnect_max_s * 1000);
  link_ = std::make_unique<SerialLink>(
      io_, link, [this](const SensorFrame& f) { on_frame(f); },
      [this](LinkState s, const std::string& why) { on_link(s, why); });

  ApiSettings api;
  api.path = config_.socket_path.empty() ? default_socket_path_to_create() : config_.socket_path;
  api.mode = static_cast<unsigned>(std::stoul(config_.socket_mode, nullptr, 8));
  api.group = config_.socket_group;
  api.control_group = config_.control_group;
  api.max_clients = config_.max_clients;
  api.max_watch_rate_hz = 1000.0 / config_.period_ms;
  api_ = std::make_unique<ApiServer>(io_, *this, api);
  if (const auto opened = api_->open(); !opened) {
    spdlog::error("{}", opened.error());
    return 1;
  }
  spdlog::info("api on {}", api.path);

  loop_ = std::make_unique<ControlLoop>(
      *controller_, ms_from(config_.period_ms), channels_,
      std::chrono::duration_cast<std::chrono::nanoseconds>(
          std::chrono::duration<double, std::milli>(config_.align_after_ms)));
  for (const auto& warning : loop_->start(config_.realtime_priority, config_.lock_memory)) {
    spdlog::warn("{}", warning);
  }
  install_fatal_signal_handlers();
  stop_signals_.async_wait([this](const boost::system::error_code& ec, int signo) {
    if (ec) return;
    spdlog::info("signal {}: stopping the robot and exiting", signo);
    shutdown();
  });
  wait_for_reload_signal();
  wait_for_outputs();
  arm_housekeeping();
  link_->start();
  spdlog::info("behaved {} on {}, control period {} ms", BEHAVE_VERSION, config_.device,
               config_.period_ms);
  io_.run();
  return 0;
}

void Daemon::on_frame(const SensorFrame& frame) {
  channels_.frames.publish(frame);
  if (!ready_sent_) {
    ready_sent_ = true;
    notifier_.ready();
    spdlog::info("the robot is streaming");
  }
}

void Daemon::on_link(LinkState state, const std::string& why) {
  const bool was_up = link_state_ == LinkState::streaming;
  link_state_ = state;
  if (api_ && (state == LinkState::streaming) != was_up) {
    api_->broadcast({{"class", "EVENT"},
                     {"event", state == LinkState::streaming ? "link_up" : "link_down"},
                     {"message", why}});
  }
  switch (state) {
    case LinkState::streaming:
      last_link_error_.clear();
      arm_fatal_stop(link_->native_handle());
      spdlog::info("link up: {}", why);
      break;
    case LinkState::stalled:
      spdlog::warn("stream stalled: {}; requesting it again", why);
      break;
    case LinkState::closed:
      arm_fatal_stop(-1);
      // Each retry fails the same way while the robot is away: say it once.
      if (why != last_link_error_) spdlog::error("link down: {}; reopening with backoff", why);
      last_link_error_ = why;
      break;
    case LinkState::opening:
      spdlog::debug("{}", why);
      break;
  }
  notifier_.status(std::string("link ") + (state == LinkState::streaming ? "up" : "down") + ": " +
                   why);
}

void Daemon::wait_for_outputs() {
  wake_.async_read_some(asio::buffer(&wake_count_, sizeof wake_count_),
                        [this](const boost::system::error_code& ec, std::size_t) {
                          if (ec) return;
                          drain_outputs();
                          wait_for_outputs();
                        });
}

void Daemon::drain_outputs() {
  channels_.status.take(status_);
  core::ControlOutput out;
  while (channels_.outputs.pop(out))
    act(out);
  delete channels_.retired_set.exchange(nullptr);  // destroyed here, off the control thread
}

void Daemon::act(const core::ControlOutput& out) {
  mode_ = out.mode;
  // The asked-for mode stands until the outputs have had time to show it (a few ticks).
  if (asked_mode_ != core::ModeRequest::none && ++outputs_since_ask_ > 8)
    asked_mode_ = core::ModeRequest::none;
  log_events(out);
  switch (out.oi_command) {
    case core::OiCommand::start:
      link_->send(oi::encode_start());
      break;
    case core::OiCommand::safe:
      link_->send(oi::encode_safe());
      break;
    case core::OiCommand::full:
      link_->send(oi::encode_full());
      break;
    case core::OiCommand::none:
      break;
  }
  if (out.send_drive) {
    link_->send(oi::encode_drive_direct(out.drive));
    if (out.fresh) sense_to_act_.record(Clock::now() - out.frame_stamp);
    drove_ = !out.drive.is_stop();
    idle_ticks_ = 0;
    return;
  }
  // Not driving: make sure the wheels are stopped, and say so again now and then in case a
  // byte was lost. The robot is never left driving uncommanded.
  if (drove_ || ++idle_ticks_ % 16 == 0) link_->send(oi::encode_drive_direct(DriveCommand::stop()));
  drove_ = false;
}

namespace {

std::string_view event_name(core::EventKind kind) {
  switch (kind) {
    case core::EventKind::mode_changed:
      return "mode_changed";
    case core::EventKind::docked:
      return "docked";
    case core::EventKind::undocked:
      return "undocked";
    case core::EventKind::contact_lost:
      return "contact_lost";
    case core::EventKind::quarantined:
      return "quarantined";
    case core::EventKind::stale_sensors:
      return "stale_sensors";
    case core::EventKind::sensors_fresh:
      return "sensors_fresh";
    case core::EventKind::safety_hold:
      return "safety_hold";
  }
  return "?";
}

}  // namespace

void Daemon::log_events(const core::ControlOutput& out) {
  for (const auto& e : out.events) {
    nlohmann::json event{{"class", "EVENT"},
                         {"event", std::string(event_name(e.kind))},
                         {"mode", std::string(core::name(out.mode))}};
    if (e.index >= 0) event["behaviour"] = behaviour_name(e.index);
    api_->broadcast(event);
    switch (e.kind) {
      case core::EventKind::mode_changed:
        spdlog::info("mode: {}", core::name(out.mode));
        notifier_.status(std::string("mode ") + std::string(core::name(out.mode)));
        break;
      case core::EventKind::docked:
        spdlog::info("docked: on powered contacts, Passive, charging");
        break;
      case core::EventKind::undocked:
        spdlog::info("undocked");
        break;
      case core::EventKind::contact_lost:
        spdlog::warn("dock contact lost without an undock request: resuming docking");
        break;
      case core::EventKind::quarantined: {
        std::string reason = "see status";
        if (e.index >= 0 && static_cast<std::size_t>(e.index) < status_.behaviour_count) {
          reason = status_.behaviours[static_cast<std::size_t>(e.index)].quarantine_reason.data();
        }
        spdlog::error("behaviour '{}' quarantined: {}", behaviour_name(e.index), reason);
        break;
      }
      case core::EventKind::stale_sensors:
        spdlog::warn("no fresh sensor frame: the robot is stopped");
        break;
      case core::EventKind::sensors_fresh:
        spdlog::info("sensor frames are fresh again");
        break;
      case core::EventKind::safety_hold:
        spdlog::warn("a wheel is dropped: holding in Passive until it is down");
        break;
    }
  }
}

void Daemon::wait_for_reload_signal() {
  reload_signal_.async_wait([this](const boost::system::error_code& ec, int) {
    if (ec) return;
    spdlog::info("SIGHUP: reloading {}", options_.config_path);
    reload();
    wait_for_reload_signal();
  });
}

// Parses and loads off the control thread; the control thread swaps the set in at its next
// tick boundary. A config that fails leaves the running set as it is.
std::string Daemon::reload() {
  notifier_.reloading();
  auto config = core::load_config(options_.config_path);
  std::string error;
  if (!config) {
    error = config.error();
  } else if (auto behaviours = core::build_behaviours(*config, options_.plugin_dir); !behaviours) {
    error = behaviours.error();
  } else {
    delete channels_.next_set.exchange(
        new std::vector<core::GuardedBehaviour>(std::move(*behaviours)));
    names_.clear();
    for (const auto& b : config->behaviours)
      names_.push_back(b.name);
    spdlog::info("reload: {} behaviours swapped in (other settings take effect at restart)",
                 names_.size());
    api_->broadcast({{"class", "EVENT"}, {"event", "reload"}, {"ok", true}});
  }
  if (!error.empty()) {
    spdlog::error("reload refused, the running behaviours stay: {}", error);
    api_->broadcast({{"class", "EVENT"}, {"event", "reload"}, {"ok", false}, {"message", error}});
  }
  notifier_.ready();
  return error;
}

std::string Daemon::push(const core::ControlRequest& request) {
  return channels_.requests.push(request) ? "" : "the control thread is busy; try again";
}

std::string Daemon::change_mode(core::ModeRequest mode) {
  const bool docked = mode_ == core::DaemonMode::docked;
  if (docked && mode != core::ModeRequest::undock) {
    return "the robot is docked and charging: only undock is taken";
  }
  if (!docked && mode == core::ModeRequest::undock) return "the robot is not docked";
  auto refused = push({core::ControlRequest::Kind::mode, mode, -1, {}, {}});
  // Until the control thread's next output shows it, the mode asked for is the one that
  // counts for the requests that follow (a drive right after "mode manual").
  if (refused.empty()) {
    asked_mode_ = mode;
    outputs_since_ask_ = 0;
  }
  return refused;
}

std::string Daemon::set_enabled(const std::string& behaviour, bool enabled) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == behaviour) {
      const auto kind =
          enabled ? core::ControlRequest::Kind::enable : core::ControlRequest::Kind::disable;
      return push({kind, core::ModeRequest::none, static_cast<int>(i), {}, {}});
    }
  }
  std::string known;
  for (const auto& n : names_)
    known += (known.empty() ? "" : ", ") + n;
  return "no behaviour '" + behaviour + "' (" + known + ")";
}

std::string Daemon::drive(DriveCommand command, std::optional<double> for_s) {
  const bool manual = mode_ == core::DaemonMode::manual || asked_mode_ == core::ModeRequest::manual;
  if (!manual) {
    return "not in manual mode (mode is " + std::string(core::name(mode_)) +
           "); ask for mode manual first";
  }
  // The dead-man: a drive lapses after manual_timeout_ms unless renewed, however long asked.
  const double timeout_s = config_.manual_timeout_ms / 1000.0;
  const double lasts_s = std::min(for_s.value_or(timeout_s), timeout_s);
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(lasts_s));
  return push({core::ControlRequest::Kind::drive, core::ModeRequest::none, -1, command, until});
}

nlohmann::json Daemon::status() {
  return status_json(status_, names_, link_state_);
}

nlohmann::json Daemon::stats() {
  return stats_json(status_, names_, link_->counters(), api_->counters(), sense_to_act_);
}

void Daemon::arm_housekeeping() {
  housekeeping_.expires_after(100ms);
  housekeeping_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) return;
    const auto now = Clock::now();
    // WATCHDOG=1 only while the control loop keeps ticking.
    if (auto interval = notifier_.watchdog_interval()) {
      const auto age = monotonic_now() - loop_->heartbeat();
      if (age < 4 * ms_from(config_.period_ms) + 50ms && now - last_watchdog_ >= *interval / 2) {
        notifier_.watchdog();
        last_watchdog_ = now;
      }
    }
    if (mode_ == core::DaemonMode::docked && config_.keep_awake_s > 0 &&
        now - last_brc_ >= std::chrono::duration<double>(config_.keep_awake_s)) {
      last_brc_ = now;
      if (!link_->pulse_brc() && !brc_warned_) {
        brc_warned_ = true;
        spdlog::warn("cannot pulse BRC through RTS on {}: a docked robot may fall asleep",
                     config_.device);
      }
    }
    arm_housekeeping();
  });
}

void Daemon::log_statistics() {
  const auto& s = status_.stats;
  const auto& link = link_->counters();
  spdlog::info(
      "statistics: {} ticks, {} missed cycles; wake lateness p50 {:.0f} us, p99 {:.0f} us, max {} "
      "us; "
      "tick p50 {:.1f} us, max {} us; sensor age p50 {:.0f} us, p99 {:.0f} us; sense-to-act p50 "
      "{:.0f} us, "
      "p99 {:.0f} us, max {} us; {} frames, {} checksum errors, {} bytes skipped, {} reconnects",
      s.ticks, s.missed_cycles, s.wake_lateness.quantile_us(0.5), s.wake_lateness.quantile_us(0.99),
      s.wake_lateness.max().count() / 1000, s.tick_time.quantile_us(0.5),
      s.tick_time.max().count() / 1000, s.sensor_age.quantile_us(0.5),
      s.sensor_age.quantile_us(0.99), sense_to_act_.quantile_us(0.5),
      sense_to_act_.quantile_us(0.99), sense_to_act_.max().count() / 1000, link.parser.frames,
      link.parser.checksum_errors, link.parser.bytes_skipped, link.reconnects);
}

void Daemon::shutdown() {
  notifier_.stopping();
  loop_->stop();
  drain_outputs();
  log_statistics();
  link_->write_now(stop_sequence());
  link_->close();
  api_->close();
  arm_fatal_stop(-1);
  io_.stop();
}

}  // namespace behave::io
