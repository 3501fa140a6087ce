#include "sim/physics/step.h"

#include <cmath>

#include "core/units.h"
#include "sim/actuators/actuators.h"

namespace brisa {

namespace {

// Integrated variables: eta (6), nu (6), boom angle, boom rate.
struct Deriv {
  Vec6 eta_dot, nu_dot;
  double boom_rate, boom_accel;
};

// The sheet is a one-sided stop: pressed against it, the boom does not move.
void pin_boom(const BoatState& s, Deriv& k) {
  const double lim = s.sheet_limit_rad;
  const bool out_stbd = s.boom_rad >= lim && k.boom_rate >= 0.0 && k.boom_accel > 0.0;
  const bool out_port = s.boom_rad <= -lim && k.boom_rate <= 0.0 && k.boom_accel < 0.0;
  if (out_stbd || out_port) {
    k.boom_rate = 0.0;
    k.boom_accel = 0.0;
  }
}

Deriv evaluate(const BoatModel& m, const World& w, const BoatState& s, const StepCache& c,
               StepData& d) {
  forward(m, w, s, c, d);
  Deriv k{d.eta_dot, d.nu_dot, s.boom_rate_radps, d.boom_accel};
  pin_boom(s, k);
  return k;
}

// Inner stages: the derivative only.
Deriv evaluate(const BoatModel& m, const World& w, const BoatState& s, const StepCache& c) {
  StateDerivative sd;
  derivative(m, w, s, c, sd);
  Deriv k{sd.eta_dot, sd.nu_dot, s.boom_rate_radps, sd.boom_accel};
  pin_boom(s, k);
  return k;
}

void advance(const BoatState& base, const Deriv& k, double h, BoatState& out) {
  out.eta = base.eta + h * k.eta_dot;
  out.nu = base.nu + h * k.nu_dot;
  out.boom_rad = base.boom_rad + h * k.boom_rate;
  out.boom_rate_radps = base.boom_rate_radps + h * k.boom_accel;
}

}  // namespace

bool state_ok(const BoatState& s, const DivergenceLimits& lim) {
  if (!s.eta.allFinite() || !s.nu.allFinite() || !std::isfinite(s.boom_rad) ||
      !std::isfinite(s.boom_rate_radps))
    return false;
  return s.nu.head<3>().squaredNorm() < lim.max_speed_mps * lim.max_speed_mps &&
         s.nu.tail<3>().squaredNorm() < lim.max_rate_radps * lim.max_rate_radps &&
         std::abs(s.eta[4]) < lim.max_abs_pitch_rad && std::abs(s.eta[2]) < lim.max_depth_m;
}

void step(const BoatModel& m, const World& w, const Actuation& a, double dt, BoatState& s,
          StepData& d, SurfaceTrack* track) {
  if (s.diverged) return;
  if (!state_ok(s)) {  // bad state handed in: flag it, never evaluate it
    s.diverged = true;
    return;
  }
  const BoatState start = s;
  apply_actuators(m, a, dt, s);

  StepCache c;
  prepare_step_cache(m, w, s, c, track);

  // classic RK4 (actuator positions held over the step)
  BoatState x = s;
  const Deriv k1 = evaluate(m, w, s, c, d);
  advance(s, k1, 0.5 * dt, x);
  x.time_s = s.time_s + 0.5 * dt;
  const Deriv k2 = evaluate(m, w, x, c);
  advance(s, k2, 0.5 * dt, x);
  const Deriv k3 = evaluate(m, w, x, c);
  advance(s, k3, dt, x);
  x.time_s = s.time_s + dt;
  const Deriv k4 = evaluate(m, w, x, c);

  const double h6 = dt / 6.0;
  s.eta += h6 * (k1.eta_dot + 2.0 * k2.eta_dot + 2.0 * k3.eta_dot + k4.eta_dot);
  s.nu += h6 * (k1.nu_dot + 2.0 * k2.nu_dot + 2.0 * k3.nu_dot + k4.nu_dot);
  s.boom_rad += h6 * (k1.boom_rate + 2.0 * k2.boom_rate + 2.0 * k3.boom_rate + k4.boom_rate);
  s.boom_rate_radps += h6 * (k1.boom_accel + 2.0 * k2.boom_accel + 2.0 * k3.boom_accel + k4.boom_accel);
  s.time_s = start.time_s + dt;
  s.eta[5] = wrap_pi(s.eta[5]);

  hold_boom_in_sheet(s);  // inelastic stop at the sheet limit

  if (!state_ok(s)) {
    const Rng rng = s.rng;
    s = start;
    s.rng = rng;
    s.diverged = true;
    if (track) track->clear();
  }
}

}  // namespace brisa
