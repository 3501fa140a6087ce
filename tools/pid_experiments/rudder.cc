// Table 4: the rudder angle when bearing away slowly (rudder_limit_rad).
#include <cstdio>

#include "core/units.h"

#include "common.h"

namespace brisa::pid_experiments {

namespace {

// ---- 4. Rudder angle when bearing away slowly: close-hauled at TWA 57 deg (heading -57, wind from 0)
// for 60 s, then the rudder held at a fixed angle to bear away (to port), the PID's sheet.
struct BearAway {
  double entry_surge = kNaN;
  std::vector<double> twa_deg, surge;  // after each step of the held rudder
};

BearAway bear_away(double wind_mps, double rudder_deg, int steps) {
  Episode e;
  const SailingPid hold = task_pid(e.layout, e.env->task(), course_holder());
  rl::ResetOptions o;
  o.wind_speed_mps = wind_mps, o.wind_from_rad = 0.0, o.heading_rad = deg2rad(-57.0);
  o.waypoint_distance_m = kFarM, o.waypoint_bearing_rad = deg2rad(-57.0);
  e.reset(o);
  BearAway b;
  for (int k = 0; k < 30; ++k)
    if (!e.step(hold)) return b;
  b.entry_surge = e.state().nu[0];
  double twa = -rad2deg(e.state().eta[5]), prev = e.state().eta[5];  // heading -57: TWA 57
  for (int k = 0; k < steps; ++k) {
    if (!e.step(hold, -1.0, -deg2rad(rudder_deg))) break;
    twa -= rad2deg(wrap_pi(e.state().eta[5] - prev));  // bearing away: the heading decreases
    prev = e.state().eta[5];
    b.twa_deg.push_back(twa);
    b.surge.push_back(e.state().nu[0]);
  }
  return b;
}

}  // namespace

// Returns false if the 30 deg rudder does not reach downwind within 30 s, or the 60 deg rudder
// turns (10-20 s) at more than half the 30 deg rudder's rate.
bool rudder_turns() {
  constexpr int kSteps = 40;  // 80 s of held rudder
  std::printf("\n4. Bearing away with a fixed rudder, %s, 4 m/s of wind from 0: close-hauled (heading -57, TWA 57,\n"
              "   the PID holding it) for 60 s, then the rudder held to port for %d s, the PID's sheet; TWA [deg]\n"
              "   (past 180: gybed) after t s of held rudder, turn rate and surge over t = 10-20 s\n"
              "   rudder  entry surge  TWA t=4   t=10   t=20   t=40  rate 10-20 s  surge 10-20 s  TWA 180 at t\n",
              kTask, 2 * kSteps);
  bool ok = true;
  double rate30 = kNaN;
  for (double r : {30.0, 35.0, 45.0, 60.0}) {
    const BearAway b = bear_away(4.0, r, kSteps);
    if (b.twa_deg.size() < kSteps) {
      std::printf("   %6.0f  the episode ended before %d s of held rudder\n", r, 2 * kSteps);
      return false;
    }
    const auto at = [&](int t_s) { return b.twa_deg[static_cast<std::size_t>(t_s / 2 - 1)]; };
    const double rate = (at(20) - at(10)) / 10.0;
    double surge = 0.0;
    for (int t = 12; t <= 20; t += 2) surge += b.surge[static_cast<std::size_t>(t / 2 - 1)] / 5.0;
    int downwind = -1;
    for (std::size_t k = 0; k < b.twa_deg.size() && downwind < 0; ++k)
      if (b.twa_deg[k] >= 180.0) downwind = 2 * static_cast<int>(k + 1);
    char down[16] = "not in 80 s";
    if (downwind > 0) std::snprintf(down, sizeof down, "%d s", downwind);
    std::printf("   %6.0f  %11.2f  %7.1f  %5.1f  %5.1f  %5.1f  %7.1f deg/s  %9.2f m/s  %12s\n", r, b.entry_surge,
                at(4), at(10), at(20), at(40), rate, surge, down);
    if (r == 30.0) rate30 = rate, ok = ok && downwind > 0 && downwind <= 30;
    if (r == 60.0) ok = ok && rate < 0.5 * rate30;
  }
  return ok;
}

}  // namespace brisa::pid_experiments
