// When a sensor samples. Samples lie on the simulation-time grid t = k T
// (T = 1 / rate), as Yara's plugins publish when frac(t / T) ~ 0 (spec
// §6.5-6.6); in addition the first update after reset() always samples, so
// a reading is valid from the first update on. A grid time counts as
// reached within kTolerance, because t is accumulated from dt steps
// (100 x 0.01 s is not exactly 1 s). O(1), no allocation; skipped grid
// points (update called less often than the rate) are not back-filled.
// Time running backward (a state reset without SensorSuite::reset()) also
// restarts the clock.
#pragma once

#include <cmath>
#include <cstdint>

namespace brisa {

class SampleClock {
 public:
  static constexpr double kTolerance = 1e-6;  ///< [s]

  explicit SampleClock(double period_s = 1.0) : period_(period_s) {}

  void reset() { started_ = false; }
  double period() const { return period_; }

  /// True when a sample is due at time t [s]; then schedules the next one.
  bool due(double t_s) {
    const bool backward = started_ && t_s < last_s_ - kTolerance;
    last_s_ = t_s;
    if (started_ && !backward && t_s < next_s_ - kTolerance) return false;
    const double k = std::floor((t_s + kTolerance) / period_);  // last grid point reached
    next_s_ = (k + 1.0) * period_;
    started_ = true;
    return true;
  }

 private:
  double period_;
  double next_s_ = 0.0;
  double last_s_ = 0.0;
  bool started_ = false;
};

}  // namespace brisa
