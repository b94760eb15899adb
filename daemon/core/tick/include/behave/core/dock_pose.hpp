// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The robot's pose from its wheel encoders, for STATUS, so that a client can draw the path
// live. The dock is the origin: on the dock the pose is reset to (0, 0) facing heading 0, so
// that every run away from it starts there. Until the robot has docked, the origin is where
// the daemon took its first frame.
#include <chrono>

#include "behave/core/modes.hpp"
#include "behave/encoder_odometry.hpp"
#include "behave/sensor_frame.hpp"

namespace behave::core {

struct Pose {
  double x_mm = 0.0;         // forward from the origin's heading
  double y_mm = 0.0;         // to the left of it
  double heading_deg = 0.0;  // anticlockwise, in (-180, 180]
  bool from_dock = false;    // the origin is the dock (false: where the daemon started)
};

class DockPose {
 public:
  // A gap this long between frames may hide wrapped or reset counts: the pose holds.
  static constexpr std::chrono::seconds counts_trusted_across{1};

  // Each tick's frame; a frame already counted (the same stamp) changes nothing.
  void update(const SensorFrame& frame, DaemonMode mode);
  Pose pose() const;

 private:
  EncoderOdometry odometry_;
  TimePoint last_stamp_{};
  bool from_dock_ = false;
};

}  // namespace behave::core
