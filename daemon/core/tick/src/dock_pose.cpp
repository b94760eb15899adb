// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/core/dock_pose.hpp"

#include <cmath>
#include <numbers>

namespace behave::core {

void DockPose::update(const SensorFrame& frame, DaemonMode mode) {
  if (frame.stamp == TimePoint{} || frame.stamp == last_stamp_) return;
  const bool gap = last_stamp_ != TimePoint{} && frame.stamp - last_stamp_ > counts_trusted_across;
  last_stamp_ = frame.stamp;
  if (mode == DaemonMode::docked) {
    odometry_ = EncoderOdometry{};
    from_dock_ = true;
  } else if (gap) {
    odometry_.reseed();
  }
  odometry_.update(frame);
}

Pose DockPose::pose() const {
  const double turns = std::round(odometry_.heading_rad() / (2 * std::numbers::pi));
  double heading_deg =
      (odometry_.heading_rad() - turns * 2 * std::numbers::pi) * 180.0 / std::numbers::pi;
  if (heading_deg <= -180.0) heading_deg += 360.0;
  return {odometry_.x_mm(), odometry_.y_mm(), heading_deg, from_dock_};
}

}  // namespace behave::core
