#include "agents/pid/sailing_pid.h"

#include <algorithm>
#include <cmath>

namespace brisa::agents {

namespace {

int sign_of(double x) { return x >= 0.0 ? 1 : -1; }

}  // namespace

SailingPid::SailingPid(const PidParams& params, const PidLimits& limits) : p_(params), lim_(limits) {}

double SailingPid::sheet(double awa_rad) const {
  const double s = p_.sheet_gain * (std::abs(awa_rad) - p_.sheet_offset_rad);
  const double hi = std::min(p_.sheet_max_rad, lim_.max_sheet_rad);
  return std::clamp(s, std::min(p_.sheet_min_rad, hi), hi);
}

bool SailingPid::can_tack(const NavInput& in, const PidMemory& m) const {
  return lim_.max_propeller_level > 0 || (!m.tack_failed && in.surge_mps >= p_.tack_min_surge_mps);
}

// The heading reference in the wind frame. beta: the waypoint's bearing in
// the wind frame; cross = d sin(beta). The waypoint inside the no-go zone
// (|beta| < beat angle) starts a beat; the beat keeps its tack until the
// waypoint comes free on this side, the boat has overstood the other tack's
// layline by what the coming manoeuvre loses, or it reaches the corridor's
// edge (or nears the episode's max distance on a tack that leads away).
double SailingPid::navigate(const NavInput& in, double heading, double beta, double cross, PidMemory& m) const {
  const double beat = p_.beat_angle_rad;
  if (!m.beating && std::abs(beta) < beat) {
    m.beating = true;
    if (m.tack_side == 0)  // the first beat: the waypoint's side, or the bow's when it is nearly dead upwind
      m.tack_side = std::abs(cross) > p_.first_tack_cross_m ? sign_of(cross) : sign_of(heading);
    else
      m.tack_side = sign_of(beta);  // continues the course it had (no manoeuvre)
  }
  if (m.beating) {
    const int s = m.tack_side;
    const double past = -s * beta - beat;  // beyond the other tack's layline [rad]
    const double need = in.surge_mps >= p_.tack_min_surge_mps ? p_.overstand_tack_m : p_.overstand_gybe_m;
    if (s * beta >= beat || (past > 0.0 && (in.distance_m * std::sin(past) >= need || past > kPi / 2)))
      m.beating = false;
    else if (s * cross < -p_.tack_half_width_m && past < 0.0)  // (at the layline: wait for the overstand)
      m.tack_side = -s;
    else if (lim_.max_distance_m > 0.0 && in.distance_m > lim_.max_distance_m - p_.distance_guard_m &&
             std::cos(s * beat - beta) < 0.0)
      m.tack_side = -s;
  }
  if (!m.beating) {
    m.tack_side = sign_of(beta);
    return beta;
  }
  // Close to the waypoint, point higher (down to pinch_angle) so that the
  // course passes within aim_radius_m of it: shooting the mark.
  double c = beat;
  if (in.distance_m < p_.pinch_distance_m && in.distance_m > p_.aim_radius_m) {
    const double aim = m.tack_side * beta + std::asin(p_.aim_radius_m / in.distance_m);
    if (aim >= p_.pinch_angle_rad) c = std::min(beat, aim);
  }
  return m.tack_side * c;
}

// Surge loop: off until the boat has been slow for propeller_on_steps, then a
// PI on (surge_ref - surge) until it is faster than propeller_off_surge_mps.
// A tack below tack_min_surge_mps engages it at once (the propeller carries
// the bow through the wind).
int SailingPid::propeller(const NavInput& in, bool tacking, PidMemory& m) const {
  if (lim_.max_propeller_level <= 0) return 0;
  m.slow_steps = in.surge_mps < p_.propeller_on_surge_mps ? m.slow_steps + 1 : 0;
  const bool assist = tacking && in.surge_mps < p_.tack_min_surge_mps;
  if (!m.propeller_on && (m.slow_steps >= p_.propeller_on_steps || assist)) {
    m.propeller_on = true;
    m.surge_integral = 0.0;
  } else if (m.propeller_on && !assist && in.surge_mps > p_.propeller_off_surge_mps) {
    m.propeller_on = false;
  }
  if (!m.propeller_on) return 0;
  const double err = p_.surge_ref_mps - in.surge_mps;
  m.surge_integral += err * lim_.period_s;
  const double max = lim_.max_propeller_level;
  if (p_.surge_ki_per_s > 0.0)  // anti-windup: the integral alone never exceeds full power
    m.surge_integral = std::clamp(m.surge_integral, 0.0, max / p_.surge_ki_per_s);
  const double level = p_.surge_kp * err + p_.surge_ki_per_s * m.surge_integral;
  return static_cast<int>(std::clamp(std::lround(level), 1L, static_cast<long>(lim_.max_propeller_level)));
}

PidCommand SailingPid::step(const NavInput& in, PidMemory& m, PidTrace* trace) const {
  // True wind = apparent wind + boat velocity (leeway neglected), in the body
  // frame; twa: where it comes from, off the bow.
  const bool first = !m.started;
  if (first) {
    m = PidMemory{};
    m.started = true;
  }
  const double tx = in.aws_mps * std::cos(in.awa_rad) - in.surge_mps;
  const double ty = in.aws_mps * std::sin(in.awa_rad);
  double tws = std::hypot(tx, ty);
  double twa = tws > 0.0 ? std::atan2(ty, tx) : 0.0;
  double awa = in.awa_rad;  // for the sheet
  if (std::isfinite(in.heading_rad) && p_.wind_filter_s > 0.0) {
    // With a compass: low-pass the true wind in the world frame, and trim to
    // the apparent wind it makes with the surge.
    const double from = wrap_pi(in.heading_rad + twa);
    if (!m.wind_filtered) {
      m.wind_filtered = true;
      m.wind_from_rad = from;
      m.wind_speed_mps = tws;
    } else {
      const double a = 1.0 - std::exp(-lim_.period_s / p_.wind_filter_s);
      m.wind_from_rad = wrap_pi(m.wind_from_rad + a * wrap_pi(from - m.wind_from_rad));
      m.wind_speed_mps += a * (tws - m.wind_speed_mps);
    }
    tws = m.wind_speed_mps;
    twa = wrap_pi(m.wind_from_rad - in.heading_rad);
    awa = std::atan2(tws * std::sin(twa), tws * std::cos(twa) + in.surge_mps);
  }
  // Wind frame: clockwise from where the true wind comes from.
  const double heading = wrap_pi(-twa);
  const double beta = wrap_pi(in.bearing_rad - twa);
  const double cross = in.distance_m * std::sin(beta);
  if (first) m.prev_heading_rad = heading;
  const double turn = wrap_pi(heading - m.prev_heading_rad);  // over the last period
  m.prev_heading_rad = heading;

  PidMode mode = PidMode::direct;
  double course = heading + in.bearing_rad;  // without wind: at the waypoint
  double e = in.bearing_rad;
  int manoeuvre_dir = 0;  // != 0: a tack or gybe turns this way (+1 clockwise)
  if (tws >= p_.min_true_wind_mps) {
    course = navigate(in, heading, beta, cross, m);
    mode = m.beating ? PidMode::beat : PidMode::direct;
    // Does the short turn to the course cross the wind? A slow boat cannot
    // tack: it bears away the long way round, through downwind.
    e = wrap_pi(course - heading);
    const double end = heading + e;
    const bool crosses = (heading < 0.0 && end > 0.0) || (heading > 0.0 && end < 0.0);
    const bool through_wind = crosses && (std::abs(heading) > p_.wind_cross_min_rad || !can_tack(in, m));
    if (m.manoeuvre == Manoeuvre::tack) {
      ++m.manoeuvre_steps;
      const bool new_side = sign_of(heading) == sign_of(course);
      if (new_side && std::abs(heading) >= p_.tack_done_rad) {
        m.manoeuvre = Manoeuvre::none;
      } else if (!new_side && m.manoeuvre_steps > p_.tack_max_steps) {
        m.manoeuvre = Manoeuvre::gybe;  // stalled before the wind: bear away instead, and gybe from now on
        m.tack_failed = true;
      }
    } else if (through_wind) {
      m.manoeuvre = can_tack(in, m) ? Manoeuvre::tack : Manoeuvre::gybe;
      m.manoeuvre_steps = 0;
    }
    if (m.manoeuvre == Manoeuvre::gybe && !crosses) m.manoeuvre = Manoeuvre::none;  // past downwind
    if (m.manoeuvre == Manoeuvre::tack) {
      manoeuvre_dir = sign_of(e);
    } else if (m.manoeuvre == Manoeuvre::gybe) {
      e -= sign_of(e) * kTwoPi;  // the long way
      manoeuvre_dir = sign_of(e);
    }
  } else {
    m.manoeuvre = Manoeuvre::none;
  }

  PidCommand c;
  if (manoeuvre_dir != 0) {
    m.integral = 0.0;
    c.rudder_rad = manoeuvre_dir * std::min(p_.manoeuvre_rudder_rad, lim_.max_rudder_rad);
  } else {
    const double T = lim_.period_s;
    if (std::abs(e) < p_.integral_band_rad && p_.heading_ki_per_s > 0.0) {
      const double lim = p_.integral_limit_rad / p_.heading_ki_per_s;
      m.integral = std::clamp(m.integral + e * T, -lim, lim);
    } else {
      m.integral = 0.0;
    }
    const double u = p_.heading_kp * e + p_.heading_ki_per_s * m.integral - p_.heading_kd_s * turn / T;
    const double lim = std::min(p_.rudder_limit_rad, lim_.max_rudder_rad);
    c.rudder_rad = std::clamp(u, -lim, lim);
  }
  if (p_.sternway_mps > 0.0 && in.surge_mps < -p_.sternway_mps) c.rudder_rad = -c.rudder_rad;
  c.sheet_rad = sheet(awa);
  c.propeller = propeller(in, m.manoeuvre == Manoeuvre::tack, m);

  if (trace) {
    trace->true_wind_mps = tws;
    trace->true_wind_angle_rad = twa;
    trace->sheet_awa_rad = awa;
    trace->waypoint_off_wind_rad = beta;
    trace->cross_track_m = cross;
    trace->mode = mode;
    trace->course_rad = wrap_pi(course);
    trace->heading_rad = heading;
    trace->error_rad = e;
    trace->manoeuvre = m.manoeuvre;
  }
  return c;
}

}  // namespace brisa::agents
