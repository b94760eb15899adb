// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// behaved itself: wiring. The I/O thread (serial link, API, signals, housekeeping) around
// the control thread; the tick's effect comes whole from the control thread and is only
// carried to the robot here. main() builds one and runs it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "behave/core/config.hpp"
#include "behave/core/controller.hpp"
#include "behave/core/quarantine_store.hpp"
#include "behave/io/api_server.hpp"
#include "behave/io/asio.hpp"
#include "behave/io/control_api.hpp"
#include "behave/io/control_loop.hpp"
#include "behave/io/event_log.hpp"
#include "behave/io/housekeeping.hpp"
#include "behave/io/notify.hpp"
#include "behave/io/recorder.hpp"
#include "behave/io/reload_worker.hpp"
#include "behave/io/serial_link.hpp"
#include "behave/io/supervisor.hpp"

namespace behave::io {

struct DaemonOptions {
  std::string config_path;
  std::string plugin_dir;           // the built-in default, when the config names none
  std::string plugin_dir_override;  // --plugin-dir: outranks the config's, on reload too
  bool check_only = false;          // --check-config: init() changes nothing on disk
  std::string trace_frames_path;    // --trace-frames: a digest of every frame taken
};

class Daemon {
 public:
  Daemon(core::Config config, DaemonOptions options);
  ~Daemon();

  // Loads and configures the behaviours; nothing touches the robot before this succeeds.
  Status init();
  // Serves until SIGTERM/SIGINT; returns the exit status.
  int run();

 private:
  Status open_api();
  void start_link();
  void start_loop();
  void wait_for_signals();
  void wait_for_reload_signal();
  void on_frame(const SensorFrame& frame);
  void on_link(LinkState state, const std::string& why);
  void wait_for_outputs();
  void drain_outputs();
  // For recordings: whether anyone records now, and handing the records to them.
  bool recording();
  void flush_recording();
  nlohmann::json recording_meta() const;
  void act(const TickOutput& out);
  void reload(ChangeDone done);
  void finish_reload(PreparedReload prepared);
  void refuse_reload(const std::string& error);
  void reload_took_effect();
  nlohmann::json stats() const;
  void shutdown();
  void log_statistics() const;
  ControlWord control_word() const;
  void open_quarantine_store();
  void apply_persisted_quarantines(std::vector<core::GuardedBehaviour>& behaviours);
  void forget_enabled_quarantines(const core::ControlOutput& out);
  [[noreturn]] void give_up_on_stuck_tick(int behaviour);

  core::Config config_;
  DaemonOptions options_;
  asio::io_context io_;
  asio::signal_set stop_signals_{io_, SIGTERM, SIGINT};
  asio::signal_set reload_signal_{io_, SIGHUP};
  asio::posix::stream_descriptor wake_;
  std::uint64_t wake_count_ = 0;
  std::unique_ptr<core::Controller> controller_;
  LoopChannels channels_;
  std::unique_ptr<ControlLoop> loop_;
  std::unique_ptr<SerialLink> link_;
  std::unique_ptr<ControlApi> control_api_;
  std::unique_ptr<ApiServer> api_;
  std::unique_ptr<EventLog> events_;
  std::unique_ptr<Housekeeping> housekeeping_;
  std::unique_ptr<Supervisor> supervisor_;
  std::unique_ptr<ReloadWorker> reload_worker_;
  Notifier notifier_;
  LinkState link_state_ = LinkState::closed;
  bool ready_sent_ = false;
  std::vector<std::string> names_;
  // The running set's plugin files, by priority, for the stuck-tick record (kept here: the
  // I/O thread must not read the set while the control thread is in it).
  std::vector<std::pair<std::string, core::FileIdentity>> plugin_files_;
  std::optional<core::QuarantineStore> quarantine_store_;
  std::vector<core::QuarantineRecord> persisted_;  // quarantines the store holds
  std::vector<TickOutput> drained_;                // one drain's outputs, reused
  core::Histogram sense_to_act_;                   // frame arrival to its drive being written
  TimePoint last_acted_frame_{};                   // the stamp of the frame last driven on
  Recorder recorder_;
  std::uint64_t seed_ = 0;  // the controller's, for a recording's meta record // for the API's
                            // recording clients
  StatusSnapshot status_;   // the newest the control thread published
  ChangeDone reload_done_;  // a reload waiting for its set to run
  std::vector<std::string> reload_names_;
  std::vector<std::pair<std::string, core::FileIdentity>> reload_plugin_files_;
};

}  // namespace behave::io
