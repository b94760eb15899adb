// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// A PID with the derivative on the measurement (no kick when the setpoint moves), dt
// clamped, a finite-checked clamped integral and a clamped output.
#include <algorithm>
#include <cmath>

namespace behave::plugins {

struct PidGains {
  double kp = 0, ki = 0, kd = 0;
  double integral_limit = 1.0;
  double output_limit = 1.0;
};

class Pid {
 public:
  explicit Pid(PidGains gains = {}) : g_(gains) {}

  // error = setpoint - measurement; the derivative acts on the measurement alone.
  double update(double setpoint, double measurement, double dt_s) {
    dt_s = std::clamp(dt_s, 1e-4, 0.1);
    const double error = setpoint - measurement;
    integral_ = std::clamp(integral_ + error * dt_s, -g_.integral_limit, g_.integral_limit);
    if (!std::isfinite(integral_)) integral_ = 0.0;
    const double derivative = primed_ ? -(measurement - last_measurement_) / dt_s : 0.0;
    last_measurement_ = measurement;
    primed_ = true;
    const double out = g_.kp * error + g_.ki * integral_ + g_.kd * derivative;
    return std::isfinite(out) ? std::clamp(out, -g_.output_limit, g_.output_limit) : 0.0;
  }
  void reset() {
    integral_ = 0.0;
    primed_ = false;
  }
  double integral() const { return integral_; }

 private:
  PidGains g_;
  double integral_ = 0.0;
  double last_measurement_ = 0.0;
  bool primed_ = false;
};

}  // namespace behave::plugins
