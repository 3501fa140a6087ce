// Table 2: a forced change of tack behind tack_min_surge_mps.
#include <cstdio>

#include "core/units.h"

#include "common.h"

namespace brisa::pid_experiments {

namespace {

// ---- 2. Forced change of tack: beating at -57 deg (wind from 0, the waypoint 100 m upwind), the
// tack side flipped after 60 s; steps until the heading is within 10 deg of the new course.
struct Change {
  double entry_surge = kNaN, upwind_m = kNaN;
  int steps = -1;  // -1: not made within 150 steps
  bool fell_back = false;  // a tack that stalled and gybed
};

Change change_tack(double wind_mps, bool tack) {
  Episode e;
  PidParams p;
  p.tack_min_surge_mps = tack ? 0.0 : std::numeric_limits<double>::infinity();
  const SailingPid pid = task_pid(e.layout, e.env->task(), p);
  rl::ResetOptions o;
  o.wind_speed_mps = wind_mps, o.wind_from_rad = 0.0, o.heading_rad = deg2rad(-57.0);
  e.reset(o);
  Change c;
  for (int k = 0; k < 30; ++k)
    if (!e.step(pid)) return c;
  e.memory.tack_side = -e.memory.tack_side;
  const double course = e.memory.tack_side * pid.params().beat_angle_rad;  // world = wind frame (wind from 0)
  c.entry_surge = e.state().nu[0];
  const double north0 = e.state().eta[0];
  for (int k = 1; k <= 150; ++k) {
    if (!e.step(pid)) return c;
    if (std::abs(wrap_pi(e.state().eta[5] - course)) < deg2rad(10.0)) {
      c.steps = k;
      c.upwind_m = e.state().eta[0] - north0;
      break;
    }
  }
  c.fell_back = e.memory.tack_failed;
  return c;
}

}  // namespace

// Returns false if a tack from the shipped PID's tack threshold (PidParams::tack_min_surge_mps,
// 1.15 m/s) or faster does not make the new course, or a gybe does not.
bool forced_changes(bool quick) {
  const std::vector<double> winds = quick ? std::vector<double>{4, 6} : std::vector<double>{2, 3, 4, 4.25, 4.5, 4.75, 5, 6};
  std::printf("\n2. Forced change of tack, %s, wind from 0, heading -57, tack side flipped after 60 s;\n"
              "   steps (2 s) until the heading is within 10 deg of the new course, upwind metres gained\n"
              "   wind  entry surge  tack: steps  upwind m  stalled->gybe   gybe: steps  upwind m\n",
              kTask);
  bool ok = true;
  for (auto w = winds.rbegin(); w != winds.rend(); ++w) {
    const Change t = change_tack(*w, true), g = change_tack(*w, false);
    std::printf("   %4g  %11.2f  %11d  %8.1f  %13s  %12d  %8.1f\n", *w, t.entry_surge, t.steps, t.upwind_m,
                t.fell_back ? "yes" : "no", g.steps, g.upwind_m);
    if (t.entry_surge >= PidParams{}.tack_min_surge_mps) ok = ok && t.steps > 0 && !t.fell_back;
    ok = ok && g.steps > 0;
  }
  return ok;
}

}  // namespace brisa::pid_experiments
