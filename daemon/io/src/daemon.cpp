// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/io/daemon.hpp"

#include <sys/eventfd.h>
#include <time.h>

#include <cstdlib>
#include <random>

#include "behave/alloc/held_bytes.hpp"
#include "behave/core/behaviour_set.hpp"
#include "behave/core/modes.hpp"
#include "behave/io/device_claim.hpp"
#include "behave/io/fatal_signals.hpp"
#include "behave/io/log.hpp"
#include "behave/io/status_json.hpp"
#include "behave/socket_path.hpp"

namespace behave::io {
namespace {

// Step budgets are measured in the control thread's CPU time: a step preempted by the
// scheduler is not the plugin's fault and must not count towards its quarantine.
std::chrono::nanoseconds thread_cpu_now() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return std::chrono::seconds(t.tv_sec) + std::chrono::nanoseconds(t.tv_nsec);
}

// The clock the frames are stamped with (steady_clock is CLOCK_MONOTONIC on Linux).
std::chrono::nanoseconds monotonic_now() {
  return Clock::now().time_since_epoch();
}

std::chrono::milliseconds ms_from(double value) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(value));
}

std::uint64_t seed_from(std::int64_t configured) {
  if (configured != 0) return static_cast<std::uint64_t>(configured);
  return std::random_device{}();
}

// Which file each behaviour's plugin came from, by priority.
std::vector<std::pair<std::string, core::FileIdentity>> plugin_files(
    const std::vector<core::GuardedBehaviour>& behaviours) {
  std::vector<std::pair<std::string, core::FileIdentity>> out;
  for (const auto& b : behaviours)
    out.emplace_back(b.plugin().path(), b.plugin().identity());
  return out;
}

// Zero drive, Start (Passive), Stop (Off): what the robot is left with.
std::vector<oi::Bytes> stop_sequence() {
  return {oi::encode_drive_direct(DriveCommand::stop()), oi::encode_start(), oi::encode_stop()};
}

oi::Bytes bytes_of(const oi::Command& command) {
  return {command.view().begin(), command.view().end()};
}

}  // namespace

Daemon::Daemon(core::Config config, DaemonOptions options)
    : config_(std::move(config)), options_(std::move(options)), wake_(io_) {
  drained_.resize(decltype(channels_.outputs)::capacity());
}

Daemon::~Daemon() {
  if (loop_) loop_->stop();
}

Status Daemon::init() {
  // Start-up has one thread: each plugin is loaded in a child first (its static initialisers
  // cannot take the daemon down).
  auto behaviours = core::build_behaviours(config_, options_.plugin_dir, true, true);
  if (!behaviours) return Error{behaviours.error()};
  for (const auto& b : config_.behaviours)
    names_.push_back(b.name);
  plugin_files_ = plugin_files(*behaviours);
  if (!options_.check_only) {
    open_quarantine_store();
    apply_persisted_quarantines(*behaviours);
  }
  const auto seed = seed_from(config_.seed);
  seed_ = seed;
  controller_ =
      std::make_unique<core::Controller>(core::controller_config(config_, seed),
                                         std::move(*behaviours), thread_cpu_now, monotonic_now);
  controller_->meter_held_bytes(alloc::thread_held_bytes);
  spdlog::info("{} behaviours loaded from {}; seed {}", names_.size(),
               config_.plugin_dir.empty() ? options_.plugin_dir : config_.plugin_dir, seed);
  return {};
}

int Daemon::run() {
  log_asynchronously();  // from here no thread waits for the journal or a slow pipe
  const int wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  channels_.wake_io_fd = wake_fd;
  wake_.assign(wake_fd);
  start_link();
  if (const auto opened = open_api(); !opened) {
    spdlog::error("{}", opened.error());
    return 1;
  }
  start_loop();
  install_fatal_signal_handlers();
  wait_for_signals();
  wait_for_reload_signal();
  wait_for_outputs();
  housekeeping_->start();
  supervisor_->start();
  if (const auto started = link_->start(); !started) {
    spdlog::error("{}", started.error());
    loop_->stop();
    api_->close();
    return 1;
  }
  spdlog::info("behaved {} on {}, control period {} ms", BEHAVE_VERSION, config_.device,
               config_.period_ms);
  // Again, now that everything with a static lifetime exists: exit handlers run last-in
  // first-out, so on a plugin's exit() the stop comes before any of them is torn down under
  // the I/O thread.
  install_exit_guard();
  io_.run();
  stop_logging_asynchronously();  // the last lines out now, not in static destructors
  return 0;
}

void Daemon::start_link() {
  LinkSettings link;
  link.device = config_.device;
  link.baud = static_cast<unsigned>(config_.baud);
  link.stream_packets = config_.stream_packets;
  link.stream_copies = config_.stream_copies;
  link.set_latency_timer = config_.set_latency_timer;
  link.stream_timeout = ms_from(config_.stream_timeout_ms);
  link.stream_retries = config_.stream_retries;
  link.reconnect_max = ms_from(config_.reconnect_max_s * 1000);
  link.trace_frames_path = options_.trace_frames_path;
  link.wire = &channels_.wire;
  link.on_descriptor = arm_fatal_stop;
  link.tap = [this](oi::RecordKind kind, std::span<const std::uint8_t> bytes, TimePoint at) {
    if (!recording()) return;
    if (kind == oi::RecordKind::from_robot) recorder_.from_robot(bytes, at);
    if (kind == oi::RecordKind::to_robot) recorder_.to_robot(bytes, at);
    if (recorder_.full()) flush_recording();
  };
  link.mode_at_start = [this]() -> std::optional<oi::Bytes> {
    // Before the first tick the config's start mode, then the mode the last tick ran in.
    const auto mode =
        status_.stats.ticks > 0
            ? status_.output.mode
            : core::parse_start_mode(config_.start_mode).value_or(core::DaemonMode::idle);
    if (mode != core::DaemonMode::automatic && mode != core::DaemonMode::manual)
      return std::nullopt;
    return config_.oi_mode == "full" ? oi::encode_full() : oi::encode_safe();
  };
  link_ = std::make_unique<SerialLink>(
      io_, link, [this](const SensorFrame& f) { on_frame(f); },
      [this](LinkState s, const std::string& why) { on_link(s, why); });
}

Status Daemon::open_api() {
  ApiSources sources{status_,
                     names_,
                     link_state_,
                     [this] { return stats(); },
                     [this](ChangeDone done) { reload(std::move(done)); },
                     [this] { return control_word(); },
                     [this] { channels_.status.take(status_); },
                     [this] { return recording_meta(); },
                     [this](const core::ApiRequest& r) {
                       if (recording()) recorder_.request(r, Clock::now());
                     }};
  control_api_ = std::make_unique<ControlApi>(io_, channels_, std::move(sources));
  ApiSettings api;
  api.path = config_.socket_path.empty() ? default_socket_path_to_create() : config_.socket_path;
  api.mode = static_cast<unsigned>(std::stoul(config_.socket_mode, nullptr, 8));
  api.group = config_.socket_group;
  api.control_group = config_.control_group;
  api.max_clients = config_.max_clients;
  api.max_clients_per_user = config_.max_clients_per_user;
  api.reserved_clients = std::min(config_.reserved_clients, config_.max_clients - 1);
  api.idle_timeout = ms_from(config_.idle_timeout_s * 1000);
  api.max_watch_rate_hz = 1000.0 / config_.period_ms;
  api_ = std::make_unique<ApiServer>(io_, *control_api_, api);
  events_ = std::make_unique<EventLog>(*api_, notifier_, names_);
  if (const auto opened = api_->open(); !opened) return opened;
  spdlog::info("api on {}", api.path);
  return {};
}

void Daemon::start_loop() {
  loop_ = std::make_unique<ControlLoop>(
      *controller_, ms_from(config_.period_ms), channels_,
      std::chrono::duration_cast<std::chrono::nanoseconds>(
          std::chrono::duration<double, std::milli>(config_.frame_grace_ms)));
  for (const auto& warning : loop_->start(config_.realtime_priority, config_.lock_memory)) {
    spdlog::warn("{}", warning);
  }
  HousekeepingSettings chores;
  chores.period = ms_from(config_.period_ms);
  chores.keep_awake = std::chrono::duration<double>(config_.keep_awake_s);
  chores.device = config_.device;
  housekeeping_ = std::make_unique<Housekeeping>(io_, chores, notifier_, *loop_, *link_);
  SupervisorSettings watch;
  watch.period = chores.period;
  watch.stuck_limit = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double, std::milli>(config_.stuck_limit_ms));
  watch.on_stuck = [this](int behaviour) { give_up_on_stuck_tick(behaviour); };
  watch.control_priority = config_.realtime_priority;
  supervisor_ = std::make_unique<Supervisor>(io_, watch, *loop_, *controller_, *link_, names_);
  ReloadSettings reload;
  reload.config_path = options_.config_path;
  reload.default_plugin_dir = options_.plugin_dir;
  reload.plugin_dir_override = options_.plugin_dir_override;
  reload_worker_ = std::make_unique<ReloadWorker>(io_, reload);
}

void Daemon::open_quarantine_store() {
  const auto dir = core::prepare_state_dir(config_.state_dir);
  if (!dir) {
    spdlog::warn(
        "{}: a behaviour quarantined for a stuck step will not stay quarantined after "
        "a restart",
        dir.error());
    return;
  }
  quarantine_store_.emplace(*dir / "quarantine.json");
  auto records = quarantine_store_->load();
  if (!records) {
    spdlog::warn("{}; starting with no persisted quarantines", records.error());
    return;
  }
  persisted_ = std::move(*records);
}

// A record whose plugin file changed since is dropped: the plugin is not the one that stuck.
void Daemon::apply_persisted_quarantines(std::vector<core::GuardedBehaviour>& behaviours) {
  if (persisted_.empty()) return;
  auto kept = core::apply_quarantines(persisted_, behaviours);
  for (const auto& r : kept)
    spdlog::warn("behaviour '{}' stays quarantined: {}", r.behaviour, r.reason);
  if (kept == persisted_) return;
  spdlog::info("{} persisted quarantine(s) cleared: their plugin files changed",
               persisted_.size() - kept.size());
  persisted_ = std::move(kept);
  if (const auto saved = quarantine_store_->save(persisted_); !saved)
    spdlog::warn("{}", saved.error());
}

// `behavectl enable NAME` clears the quarantine in the tick; here, its record.
void Daemon::forget_enabled_quarantines(const core::ControlOutput& out) {
  if (persisted_.empty()) return;
  const auto before = persisted_.size();
  for (const auto& reply : out.replies) {
    if (reply.refusal != core::Refusal::none || !reply.enabled || reply.behaviour < 0 ||
        static_cast<std::size_t>(reply.behaviour) >= names_.size())
      continue;
    const auto& name = names_[static_cast<std::size_t>(reply.behaviour)];
    std::erase_if(persisted_, [&](const core::QuarantineRecord& r) { return r.behaviour == name; });
  }
  if (persisted_.size() == before) return;
  spdlog::info("persisted quarantine cleared: the behaviour was enabled again");
  if (const auto saved = quarantine_store_->save(persisted_); !saved)
    spdlog::warn("{}", saved.error());
}

// The tick will not come back. Stop the robot, record who was in step, and end the process
// without running any destructor (the stuck code is still running): systemd restarts it.
void Daemon::give_up_on_stuck_tick(int behaviour) {
  link_->write_now(stop_sequence());
  const bool known = behaviour >= 0 && static_cast<std::size_t>(behaviour) < names_.size();
  const std::string name = known ? names_[static_cast<std::size_t>(behaviour)] : "";
  if (known && quarantine_store_) {
    const auto& [path, identity] = plugin_files_[static_cast<std::size_t>(behaviour)];
    persisted_.push_back({name, path, identity,
                          "stuck in step over " + std::to_string(int(config_.stuck_limit_ms)) +
                              " ms before a restart; enable it or change its plugin to clear"});
    if (const auto saved = quarantine_store_->save(persisted_); !saved)
      spdlog::error("{}", saved.error());
  }
  spdlog::error(
      "the control thread has been stuck for over {} ms{}: robot stopped; exiting {} so that "
      "the service restarts{}",
      int(config_.stuck_limit_ms), known ? " in behaviour '" + name + "'" : "",
      stuck_tick_exit_status,
      known && quarantine_store_
          ? "; it stays quarantined (" + quarantine_store_->file().string() + ")"
          : "");
  flush_logs_within(std::chrono::milliseconds(200));
  link_->write_now(stop_sequence());
  release_device(link_->native_handle());
  std::_Exit(stuck_tick_exit_status);
}

ControlWord Daemon::control_word() const {
  if (!supervisor_ || !supervisor_->stalled()) return {};
  return {true, supervisor_->stalled_in()};
}

void Daemon::wait_for_signals() {
  stop_signals_.async_wait([this](const boost::system::error_code& ec, int signo) {
    if (ec) return;
    spdlog::info("signal {}: stopping the robot and exiting", signo);
    shutdown();
  });
}

void Daemon::wait_for_reload_signal() {
  reload_signal_.async_wait([this](const boost::system::error_code& ec, int) {
    if (ec) return;
    spdlog::info("SIGHUP: reloading {}", options_.config_path);
    reload([](const ChangeResult&) {});
    wait_for_reload_signal();
  });
}

void Daemon::on_frame(const SensorFrame& frame) {
  channels_.frames.publish(frame);
  channels_.frame_landed.notify();
  if (!ready_sent_) {
    ready_sent_ = true;
    notifier_.ready();
    spdlog::info("the robot is streaming");
  }
}

void Daemon::on_link(LinkState state, const std::string& why) {
  link_state_ = state;
  if (events_) events_->link(state, why);
}

// Readiness, then one read: a read armed again at once would first try the eventfd, find it
// empty (EAGAIN) and only then wait, a wasted system call every tick.
void Daemon::wait_for_outputs() {
  wake_.async_wait(asio::posix::descriptor_base::wait_read,
                   [this](const boost::system::error_code& ec) {
                     if (ec) return;
                     [[maybe_unused]] const auto n =
                         ::read(wake_.native_handle(), &wake_count_, sizeof wake_count_);
                     drain_outputs();
                     wait_for_outputs();
                   });
}

void Daemon::drain_outputs() {
  // Read before the pops: every output counted in it is among them.
  const std::uint64_t handed = channels_.wire.handed();
  std::size_t count = 0;
  while (count < drained_.size() && channels_.outputs.pop(drained_[count]))
    ++count;
  // The snapshot is published before its output, so taken after the outputs it shows at
  // least their ticks: a reply sent below is never followed by an older status.
  channels_.status.take(status_);
  for (std::size_t i = 0; i < count; ++i)
    act(drained_[i]);
  link_->flushed_when_written(handed);
  flush_recording();
  std::unique_ptr<BehaviourSet> retired;
  while (channels_.retired_set.pop(retired))
    retired.reset();  // destroyed here, off the control thread
}

// The tick's effect, carried as it is: every command whole, in order.
void Daemon::act(const TickOutput& out) {
  if (out.new_behaviour_set) reload_took_effect();
  forget_enabled_quarantines(out);
  housekeeping_->set_mode(out.mode);
  events_->tick(out, status_);
  if (!out.on_wire) {
    for (const auto& command : out.commands)
      link_->send(bytes_of(command));  // recorded by the link's tap once written
  }
  const TimePoint written = out.on_wire ? out.written_at : Clock::now();
  if (recording()) {
    if (out.on_wire) {
      for (const auto& command : out.commands)
        recorder_.to_robot(bytes_of(command), out.written_at);
    }
    recorder_.decision(out, names_, written);
  }
  // A frame's first drive only: a deadline tick on a late frame's predecessor repeats the
  // drive, and its age is the frame's lateness, not the time taken to act on it.
  if (out.send_drive && out.fresh && out.frame_stamp != last_acted_frame_) {
    sense_to_act_.record(written - out.frame_stamp);
    last_acted_frame_ = out.frame_stamp;
  }
  control_api_->answer(out.replies);
}

bool Daemon::recording() {
  const bool anyone = api_ && api_->recorders() > 0;
  if (anyone != recorder_.active()) recorder_.set_active(anyone);
  return anyone;
}

void Daemon::flush_recording() {
  if (!recording() || !recorder_.has_pending()) return;
  const auto records = recorder_.take();
  api_->send_recording(records);
}

// What a player or a lockstep replay needs to read the recording as this daemon did.
nlohmann::json Daemon::recording_meta() const {
  const auto utc = std::chrono::system_clock::now();
  return {{"started_unix_ns",
           std::chrono::duration_cast<std::chrono::nanoseconds>(utc.time_since_epoch()).count()},
          {"baud", config_.baud},
          {"stream_packets", config_.stream_packets},
          {"stream_copies", link_ ? link_->counters().stream_copies : config_.stream_copies},
          {"period_ms", config_.period_ms},
          {"oi_mode", config_.oi_mode},
          {"config", options_.config_path},
          {"behaviours", names_},
          {"seed", seed_}};
}

// Checked and loaded on the reload worker, off both hot threads; the control thread swaps
// the set in at its next tick boundary, and the reply waits for that tick. A config that
// fails leaves the running set as it is.
void Daemon::reload(ChangeDone done) {
  if (reload_done_ || reload_worker_->busy()) {
    done({"a reload is already under way"});
    return;
  }
  notifier_.reloading();
  reload_done_ = std::move(done);
  reload_worker_->start([this](PreparedReload prepared) { finish_reload(std::move(prepared)); });
}

void Daemon::finish_reload(PreparedReload prepared) {
  if (!prepared.error.empty()) return refuse_reload(prepared.error);
  apply_persisted_quarantines(prepared.behaviours);
  auto files = plugin_files(prepared.behaviours);
  if (!channels_.next_set.push(std::make_unique<BehaviourSet>(std::move(prepared.behaviours))))
    return refuse_reload("the control thread has not taken the last reload yet");
  reload_plugin_files_ = std::move(files);
  reload_names_.clear();
  for (const auto& b : prepared.config->behaviours)
    reload_names_.push_back(b.name);
}

void Daemon::refuse_reload(const std::string& error) {
  spdlog::error("reload refused, the running behaviours stay: {}", error);
  api_->broadcast({{"class", "EVENT"}, {"event", "reload"}, {"ok", false}, {"message", error}});
  notifier_.ready();
  if (auto done = std::exchange(reload_done_, nullptr)) done({error});
}

void Daemon::reload_took_effect() {
  names_ = std::move(reload_names_);
  reload_names_.clear();
  plugin_files_ = std::move(reload_plugin_files_);
  spdlog::info("reload: {} behaviours swapped in (other settings take effect at restart)",
               names_.size());
  api_->broadcast({{"class", "EVENT"}, {"event", "reload"}, {"ok", true}});
  notifier_.ready();
  if (auto done = std::exchange(reload_done_, nullptr)) done({"", {{"behaviours", names_}}});
}

nlohmann::json Daemon::stats() const {
  auto j = stats_json(status_, names_, link_->counters(), api_->counters(), sense_to_act_);
  j["supervisor"] = {{"stalled", supervisor_->stalled()},
                     {"stops_written", supervisor_->stops_written()},
                     {"direct_stops_written", supervisor_->direct_stops_written()}};
  return j;
}

void Daemon::log_statistics() const {
  const auto& s = status_.stats;
  const auto& link = link_->counters();
  spdlog::info(
      "statistics: {} ticks ({} on a frame, {} on the deadline; {} frames passed over), {} missed "
      "cycles; wake lateness p50 {:.0f} us, p99 {:.0f} us, max {} "
      "us; tick p50 {:.1f} us, max {} us; sensor age p50 {:.0f} us, p99 {:.0f} us; sense-to-act "
      "p50 {:.0f} us, p99 {:.0f} us, max {} us; {} frames, {} checksum errors, {} bytes skipped, "
      "{} reconnects",
      s.ticks, s.frame_wakes, s.deadline_wakes, s.frames_passed_over, s.missed_cycles,
      s.wake_lateness.quantile_us(0.5), s.wake_lateness.quantile_us(0.99),
      s.wake_lateness.max().count() / 1000, s.tick_time.quantile_us(0.5),
      s.tick_time.max().count() / 1000, s.sensor_age.quantile_us(0.5),
      s.sensor_age.quantile_us(0.99), sense_to_act_.quantile_us(0.5),
      sense_to_act_.quantile_us(0.99), sense_to_act_.max().count() / 1000, link.parser.frames,
      link.parser.checksum_errors, link.parser.bytes_skipped, link.reconnects);
}

void Daemon::shutdown() {
  notifier_.stopping();
  // The stop first, whatever the control thread is doing; then it gets a bounded time.
  link_->write_now(stop_sequence());
  if (!loop_->stop_within(std::chrono::milliseconds(500))) {
    const int in = controller_->stepping();
    spdlog::error(
        "the control thread did not end (behaviour '{}' still in step): exiting without it",
        in >= 0 && static_cast<std::size_t>(in) < names_.size()
            ? names_[static_cast<std::size_t>(in)]
            : "none");
    // The stop thread's zero drives would land inside the sequence: it ends first (it never
    // waits on the control thread), and the sequence goes out whole.
    supervisor_->stop();
    link_->write_now(stop_sequence());
    release_device(link_->native_handle());
    flush_logs_within(std::chrono::milliseconds(200));
    std::_Exit(1);  // its code is still running: no destructor may pull it from under it
  }
  // What the last ticks decided is not sent: the robot has been told to stop.
  TickOutput discarded;
  while (channels_.outputs.pop(discarded)) {
  }
  channels_.status.take(status_);
  log_statistics();
  supervisor_->stop();  // the control thread has ended on purpose: nothing is overdue
  link_->write_now(stop_sequence());
  arm_fatal_stop(-1);  // before the descriptor is closed (and its number free for reuse)
  link_->close();
  api_->close();
  io_.stop();
  if (reload_worker_->busy()) {
    // Its thread is in a plugin's configure: nothing may be destroyed under it.
    spdlog::warn("a reload was still loading plugins: exiting without waiting for it");
    flush_logs_within(std::chrono::milliseconds(200));
    request_exit();
    std::_Exit(0);
  }
}

}  // namespace behave::io
