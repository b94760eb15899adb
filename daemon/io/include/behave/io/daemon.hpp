#pragma once
// behaved itself: the I/O thread (serial link, signals, notify, reload) around the control
// thread. main() builds one and runs it.
#include <memory>
#include <string>

#include "behave/core/config.hpp"
#include "behave/core/controller.hpp"
#include "behave/io/api_server.hpp"
#include "behave/io/asio.hpp"
#include "behave/io/control_loop.hpp"
#include "behave/io/notify.hpp"
#include "behave/io/serial_link.hpp"

namespace behave::io {

struct DaemonOptions {
  std::string config_path;
  std::string plugin_dir;  // the command line's or the built-in default
};

class Daemon : public ApiBackend {
 public:
  Daemon(core::Config config, DaemonOptions options);
  ~Daemon() override;

  // Loads and configures the behaviours; nothing touches the robot before this succeeds.
  Status init();
  // Serves until SIGTERM/SIGINT; returns the exit status.
  int run();

 private:
  // ApiBackend: answers built here, on the I/O thread.
  nlohmann::json status() override;
  nlohmann::json stats() override;
  std::string change_mode(core::ModeRequest mode) override;
  std::string set_enabled(const std::string& behaviour, bool enabled) override;
  std::string drive(DriveCommand drive, std::optional<double> for_s) override;
  std::string reload() override;
  std::string push(const core::ControlRequest& request);
  void wait_for_reload_signal();
  void on_frame(const SensorFrame& frame);
  void on_link(LinkState state, const std::string& why);
  void wait_for_outputs();
  void drain_outputs();
  void act(const core::ControlOutput& out);
  void log_events(const core::ControlOutput& out);
  void shutdown();
  void log_statistics();
  void arm_housekeeping();
  std::string behaviour_name(int index) const;

  core::Config config_;
  DaemonOptions options_;
  asio::io_context io_;
  asio::signal_set stop_signals_{io_, SIGTERM, SIGINT};
  asio::signal_set reload_signal_{io_, SIGHUP};
  asio::posix::stream_descriptor wake_;
  asio::steady_timer housekeeping_{io_};
  std::unique_ptr<core::Controller> controller_;
  LoopChannels channels_;
  std::unique_ptr<ControlLoop> loop_;
  std::unique_ptr<SerialLink> link_;
  std::unique_ptr<ApiServer> api_;
  LinkState link_state_ = LinkState::closed;
  Notifier notifier_;
  std::uint64_t wake_count_ = 0;
  std::vector<std::string> names_;
  core::Histogram sense_to_act_;  // frame arrival to its drive command being written
  StatusSnapshot status_;         // the newest the control thread published
  core::DaemonMode mode_ = core::DaemonMode::idle;
  core::ModeRequest asked_mode_ = core::ModeRequest::none;  // accepted, not yet ticked
  int outputs_since_ask_ = 0;
  bool ready_sent_ = false;
  std::string last_link_error_;
  bool drove_ = false;  // the last drive sent was not a stop
  int idle_ticks_ = 0;
  Clock::time_point last_brc_{};
  bool brc_warned_ = false;
  Clock::time_point last_watchdog_{};
};

}  // namespace behave::io
