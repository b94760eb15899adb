// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Heading, distance and position from the wheel encoders (packets 43/44), which the shipped
// behaviours and the daemon's STATUS pose trust more than the robot's own angle packet (it
// under-reports turns). Feed it every frame, or any later one: the counts are cumulative, so
// a frame passed over loses nothing but the arc's curvature between the two.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "behave/geometry.hpp"
#include "behave/sensor_frame.hpp"

namespace behave {

class EncoderOdometry {
 public:
  void update(const SensorFrame& f) {
    if (started_) {
      const double left_mm =
          create2::encoder_delta(left_, f.left_encoder_counts) * create2::mm_per_encoder_count;
      const double right_mm =
          create2::encoder_delta(right_, f.right_encoder_counts) * create2::mm_per_encoder_count;
      const double forward_mm = (right_mm + left_mm) / 2.0;
      const double turn_rad = (right_mm - left_mm) / create2::wheelbase_mm;
      const double mid_heading = heading_rad_ + turn_rad / 2.0;
      x_mm_ += forward_mm * std::cos(mid_heading);
      y_mm_ += forward_mm * std::sin(mid_heading);
      heading_rad_ += turn_rad;
      travelled_mm_ += forward_mm;
      driven_mm_ += std::abs(forward_mm);
    }
    left_ = f.left_encoder_counts;
    right_ = f.right_encoder_counts;
    started_ = true;
  }
  // The next frame only seeds the counts: after a gap in which they may have wrapped or been
  // reset (a robot power-cycled), the pose stays where it was instead of jumping.
  void reseed() { started_ = false; }
  double heading_rad() const { return heading_rad_; }    // unwrapped: counts whole turns
  double travelled_mm() const { return travelled_mm_; }  // signed: backwards subtracts
  double driven_mm() const { return driven_mm_; }        // either way: only grows
  double x_mm() const { return x_mm_; }                  // from where the odometry started
  double y_mm() const { return y_mm_; }

 private:
  bool started_ = false;
  std::uint16_t left_ = 0, right_ = 0;
  double heading_rad_ = 0.0, travelled_mm_ = 0.0, driven_mm_ = 0.0, x_mm_ = 0.0, y_mm_ = 0.0;
};

}  // namespace behave
