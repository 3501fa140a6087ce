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

// The sheet is a one-sided stop that moves with the winch (limit rate lr,
// + = easing): pressed against it, the boom moves with it.
void pin_boom(const BoatState& s, double lr, Deriv& k) {
  const double lim = s.sheet_limit_rad;
  const bool out_stbd = s.boom_rad >= lim && k.boom_rate >= lr && k.boom_accel > 0.0;
  const bool out_port = s.boom_rad <= -lim && k.boom_rate <= -lr && k.boom_accel < 0.0;
  if (out_stbd || out_port) {
    k.boom_rate = out_stbd ? lr : -lr;
    k.boom_accel = 0.0;
  }
}

Deriv evaluate(const BoatModel& m, const World& w, const BoatState& s, double lr, const StepCache& c,
               StepData& d) {
  forward(m, w, s, c, d);
  Deriv k{d.eta_dot, d.nu_dot, s.boom_rate_radps, d.boom_accel};
  pin_boom(s, lr, k);
  return k;
}

// Inner stages: the derivative only.
Deriv evaluate(const BoatModel& m, const World& w, const BoatState& s, double lr, const StepCache& c) {
  StateDerivative sd;
  derivative(m, w, s, c, sd);
  Deriv k{sd.eta_dot, sd.nu_dot, s.boom_rate_radps, sd.boom_accel};
  pin_boom(s, lr, k);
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
      !std::isfinite(s.boom_rate_radps) || !std::isfinite(s.rudder_rad) || !std::isfinite(s.sheet_limit_rad))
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
  // servo and winch at each stage's time (they move linearly until they arrive)
  const ActuatorMotion rudder = rudder_motion(m, s.rudder_rad, a.rudder_rad);
  const ActuatorMotion sheet = sheet_motion(m, s.sheet_limit_rad, a.sheet_rad);
  s.propeller_level = propeller_level(m, a.propeller);
  hold_boom_in_sheet(s, sheet.rate_at(0.0));

  StepCache c;
  prepare_step_cache(m, w, s, c, track);
  const double r_half = rudder.at(0.5 * dt), r_end = rudder.at(dt);
  SinCosOf<Double4> rudder_sc{};
  if (rudder.moving()) rudder_sc = fast_sincos(Double4{r_half, r_end, 0.0, 0.0});

  // classic RK4
  BoatState x = s;
  const Deriv k1 = evaluate(m, w, s, sheet.rate_at(0.0), c, d);
  x.time_s = s.time_s + 0.5 * dt;
  x.rudder_rad = r_half;
  x.sheet_limit_rad = sheet.at(0.5 * dt);
  if (rudder.moving()) set_rudder_chord(c, rudder_sc.cos[0], rudder_sc.sin[0]);
  const double lr_half = sheet.rate_at(0.5 * dt);
  advance(s, k1, 0.5 * dt, x);
  const Deriv k2 = evaluate(m, w, x, lr_half, c);
  advance(s, k2, 0.5 * dt, x);
  const Deriv k3 = evaluate(m, w, x, lr_half, c);
  x.time_s = s.time_s + dt;
  x.rudder_rad = r_end;
  x.sheet_limit_rad = sheet.at(dt);
  if (rudder.moving()) set_rudder_chord(c, rudder_sc.cos[1], rudder_sc.sin[1]);
  advance(s, k3, dt, x);
  const Deriv k4 = evaluate(m, w, x, sheet.rate_at(dt), c);

  const double h6 = dt / 6.0;
  s.eta += h6 * (k1.eta_dot + 2.0 * k2.eta_dot + 2.0 * k3.eta_dot + k4.eta_dot);
  s.nu += h6 * (k1.nu_dot + 2.0 * k2.nu_dot + 2.0 * k3.nu_dot + k4.nu_dot);
  s.boom_rad += h6 * (k1.boom_rate + 2.0 * k2.boom_rate + 2.0 * k3.boom_rate + k4.boom_rate);
  s.boom_rate_radps += h6 * (k1.boom_accel + 2.0 * k2.boom_accel + 2.0 * k3.boom_accel + k4.boom_accel);
  s.time_s = start.time_s + dt;
  s.eta[5] = wrap_pi(s.eta[5]);
  s.rudder_rad = r_end;
  s.sheet_limit_rad = x.sheet_limit_rad;

  hold_boom_in_sheet(s, sheet.rate_at(dt));  // inelastic stop at the sheet limit

  keep_or_flag(s, start, track);
}

void keep_or_flag(BoatState& s, const BoatState& start, SurfaceTrack* track) {
  if (state_ok(s)) return;
  const Rng rng = s.rng;
  s = start;
  s.rng = rng;
  s.diverged = true;
  if (track) track->clear();
}

}  // namespace brisa
