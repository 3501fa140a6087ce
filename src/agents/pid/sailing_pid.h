// The sailing PID (paper §5.2.1, ARCHITECTURE.md §8, docs/agents.md): two
// decoupled loops, heading -> rudder and surge -> propeller, under a small
// navigator that picks the heading reference the way a sailor does: straight
// at the waypoint when it can be sailed, else close-hauled (beating) on one
// tack until the boat has overstood the other tack's layline, inside a
// corridor about the wind line through the waypoint; the sheet trimmed from
// the apparent wind angle; a change of tack through the wind only with enough
// speed, else bearing away through downwind (a gybe). Everything is relative
// to the bow, so no compass is needed: the true wind is estimated from the
// apparent wind and the surge.
//
// SailingPid is immutable and may be shared; each boat (env) has its own
// PidMemory. step() does not allocate.
#pragma once

#include <limits>

#include "core/units.h"

namespace brisa::agents {

/// Gains and rules of the sailing PID, SI and radians. The defaults are the
/// tuned values of docs/agents.md (Eboat62-v0 / Eboat63-v0, 2 s control
/// period, true wind 2-6 m/s).
struct PidParams {
  // Navigator
  double beat_angle_rad = deg2rad(57.0);      ///< close-hauled course off the true wind (best VMG 50-62 deg) [rad]
  double tack_half_width_m = 85.0;            ///< corridor half-width about the wind line through the waypoint [m]
  double first_tack_cross_m = 15.0;           ///< first beat: the waypoint's side if it is this far off the wind line, else the bow's [m]
  double overstand_gybe_m = 20.0;             ///< change tacks this far past the other tack's layline if it will be a gybe ... [m]
  double overstand_tack_m = 2.0;              ///< ... or a tack [m]
  double pinch_distance_m = 15.0;             ///< closer than this to the waypoint, a beat may point up ...
  double pinch_angle_rad = deg2rad(35.0);     ///< ... to this angle off the true wind ... [rad]
  double aim_radius_m = 3.5;                  ///< ... to pass within this distance of the waypoint [m]
  double distance_guard_m = 25.0;             ///< this close to the episode's max distance, leave a tack that leads away [m]
  double min_true_wind_mps = 0.5;             ///< below this estimate there is no no-go zone: steer at the waypoint [m/s]
  double wind_filter_s = 10.0;                ///< time constant of the true-wind low-pass (with a compass heading only) [s]
  // Heading loop (paper Eq. 9): rudder = kp e + ki int(e) dt - kd dpsi/dt, clamped
  double heading_kp = 1.0;                    ///< [rad rudder / rad error]
  double heading_ki_per_s = 0.1;              ///< [rad rudder / (rad s)]
  double heading_kd_s = 0.5;                  ///< [rad rudder / (rad/s) of turn rate]
  double integral_band_rad = deg2rad(20.0);   ///< the integral runs while |e| < this, else resets to 0 (anti-windup) [rad]
  double integral_limit_rad = deg2rad(10.0);  ///< |ki int(e) dt| <= this [rad rudder]
  double rudder_limit_rad = deg2rad(35.0);    ///< |rudder| of the heading loop (beyond it the rudder brakes more than it turns) [rad]
  double manoeuvre_rudder_rad = deg2rad(30.0);  ///< |rudder| while tacking or gybing [rad]
  double sternway_mps = 0.05;                 ///< going astern faster than this, the rudder is reversed (0: never) [m/s]
  // Changing tacks
  double tack_min_surge_mps = 1.15;           ///< tack through the wind only from this surge (else gybe) [m/s]
  double tack_done_rad = deg2rad(15.0);       ///< a tack is done when the bow is this far past the wind [rad]
  int tack_max_steps = 4;                     ///< a tack not past the wind after this many steps becomes a gybe
  double wind_cross_min_rad = deg2rad(10.0);  ///< a fast boat steers straight across the wind when the bow is this close to it [rad]
  // Sheet = clamp(gain (|AWA| - offset), min, max): the sail at a fixed angle of attack
  double sheet_gain = 1.0;
  double sheet_offset_rad = deg2rad(27.0);
  double sheet_min_rad = 0.0;
  double sheet_max_rad = deg2rad(65.0);
  // Surge loop (propeller): only with a propeller, only when needed
  double surge_ref_mps = 1.0;                 ///< speed the propeller holds while engaged [m/s]
  double surge_kp = 4.0;                      ///< [level / (m/s)]
  double surge_ki_per_s = 0.5;                ///< [level / (m/s s)]
  double propeller_on_surge_mps = 0.3;        ///< engage below this surge ...
  int propeller_on_steps = 3;                 ///< ... for this many consecutive steps (or to carry a slow tack)
  double propeller_off_surge_mps = 0.8;       ///< disengage above this surge [m/s]
};

/// What the controller may command, from the boat and the task.
struct PidLimits {
  double max_rudder_rad = deg2rad(60.0);
  double max_sheet_rad = deg2rad(90.0);
  int max_propeller_level = 0;  ///< 0: the task has no propeller (then the command is always 0)
  double period_s = 2.0;        ///< control period [s]
  double max_distance_m = 0.0;  ///< the episode fails beyond this distance (0: no limit) [m]
};

/// Navigation inputs, SI, relative to the bow.
struct NavInput {
  double distance_m = 0.0;   ///< horizontal distance to the waypoint
  double bearing_rad = 0.0;  ///< waypoint bearing - heading, + = waypoint to starboard
  double surge_mps = 0.0;    ///< through the water
  double aws_mps = 0.0;      ///< apparent wind speed
  double awa_rad = 0.0;      ///< apparent wind angle: 0 = head to wind, + = from starboard
  /// Compass heading when the platform has one (NaN: unknown, as in the RL
  /// tasks): the true wind direction is then low-passed in the world frame,
  /// which removes the masthead's wave motion from the wind estimate.
  double heading_rad = std::numeric_limits<double>::quiet_NaN();
};

struct PidCommand {
  double sheet_rad = 0.0;   ///< sheet (boom limit), 0 = in
  double rudder_rad = 0.0;  ///< + turns to starboard
  int propeller = 0;        ///< level, 0 = off
};

enum class PidMode { direct, beat };
enum class Manoeuvre { none, tack, gybe };

/// Per-boat (per-episode) memory; value-initialised = a new episode.
struct PidMemory {
  bool started = false;
  bool beating = false;           ///< the navigator is beating (else it steers at the waypoint)
  int tack_side = 0;              ///< +1: course clockwise of the wind (wind over port), -1: anticlockwise; 0: unset
  Manoeuvre manoeuvre = Manoeuvre::none;
  int manoeuvre_steps = 0;
  bool tack_failed = false;       ///< a tack stalled this episode: gybe from now on
  double prev_heading_rad = 0.0;  ///< bow in the wind frame at the previous step (D term)
  double integral = 0.0;          ///< int(e) dt [rad s]
  int slow_steps = 0;             ///< consecutive steps below propeller_on_surge_mps
  bool propeller_on = false;
  double surge_integral = 0.0;    ///< int(u_ref - u) dt [m]
  bool wind_filtered = false;     ///< the low-passed true wind below is set (compass heading known)
  double wind_from_rad = 0.0;     ///< low-passed true wind: where it comes from, compass [rad]
  double wind_speed_mps = 0.0;    ///< low-passed true wind speed [m/s]
};

/// What the controller decided on a step (tests, debugging). The wind frame
/// measures angles clockwise from where the true wind comes from.
struct PidTrace {
  double true_wind_mps = 0.0;          ///< estimate
  double true_wind_angle_rad = 0.0;    ///< where the true wind comes from, off the bow, + = starboard
  double sheet_awa_rad = 0.0;          ///< the apparent wind angle the sheet is trimmed to (filtered with a compass)
  double waypoint_off_wind_rad = 0.0;  ///< the waypoint's bearing in the wind frame
  double cross_track_m = 0.0;          ///< the waypoint's offset across the wind (+ = clockwise side)
  PidMode mode = PidMode::direct;
  double course_rad = 0.0;             ///< heading reference, wind frame
  double heading_rad = 0.0;            ///< bow, wind frame
  double error_rad = 0.0;              ///< heading error the loop used (the long way round in a gybe)
  Manoeuvre manoeuvre = Manoeuvre::none;
};

class SailingPid {
 public:
  explicit SailingPid(const PidParams& params = {}, const PidLimits& limits = {});

  const PidParams& params() const { return p_; }
  const PidLimits& limits() const { return lim_; }

  /// One control period: commands from the navigation inputs; updates m.
  PidCommand step(const NavInput& in, PidMemory& m, PidTrace* trace = nullptr) const;

  /// Sheet from the apparent wind angle (grows with |AWA|).
  double sheet(double awa_rad) const;

 private:
  double navigate(const NavInput& in, double heading, double beta, double cross, PidMemory& m) const;
  int propeller(const NavInput& in, bool tacking, PidMemory& m) const;
  bool can_tack(const NavInput& in, const PidMemory& m) const;

  PidParams p_;
  PidLimits lim_;
};

}  // namespace brisa::agents
