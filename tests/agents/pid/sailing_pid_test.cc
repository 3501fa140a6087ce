// The sailing PID's decisions (docs/agents.md): no-go detection and beating,
// the corridor and the layline, tack vs gybe, sheet trim, rudder signs, the
// propeller only where the task has one.
#include "agents/pid/sailing_pid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/units.h"

namespace brisa::agents {
namespace {

// Inputs of a boat whose bow is `heading_deg` clockwise of where a true wind
// of `tws` comes from, with the waypoint `distance` m away at `wp_deg`
// clockwise of the wind (both in the wind frame), moving at `surge`.
NavInput situation(double distance, double wp_deg, double heading_deg, double surge, double tws = 4.0) {
  const double twa = -deg2rad(heading_deg);  // where the wind comes from, off the bow
  NavInput in;
  in.distance_m = distance;
  in.bearing_rad = wrap_pi(deg2rad(wp_deg) + twa);
  in.surge_mps = surge;
  // apparent = true - boat velocity: the air relative to the boat
  const double ax = tws * std::cos(twa) + surge, ay = tws * std::sin(twa);
  in.aws_mps = std::hypot(ax, ay);
  in.awa_rad = std::atan2(ay, ax);
  return in;
}

// Memory of a boat already sailing on `heading_deg` (no D kick), optionally beating on a tack.
PidMemory sailing(double heading_deg, int tack_side = 0) {
  PidMemory m;
  m.started = true;
  m.prev_heading_rad = deg2rad(heading_deg);
  m.beating = tack_side != 0;
  m.tack_side = tack_side;
  return m;
}

double deg(double rad) { return rad2deg(rad); }

TEST(SailingPid, EstimatesTheTrueWindFromTheApparentWindAndTheSurge) {
  const SailingPid pid;
  PidMemory m;
  PidTrace t;
  pid.step(situation(100, 90, 40, 1.2, 5.0), m, &t);
  EXPECT_NEAR(t.true_wind_mps, 5.0, 1e-9);
  EXPECT_NEAR(deg(t.true_wind_angle_rad), -40.0, 1e-9);
  EXPECT_NEAR(deg(t.heading_rad), 40.0, 1e-9);
  EXPECT_NEAR(deg(t.waypoint_off_wind_rad), 90.0, 1e-9);
}

TEST(SailingPid, WaypointDeadUpwindIsBeatenCloseHauledNotSteeredAt) {
  const SailingPid pid;
  for (double heading : {30.0, -30.0, 100.0, -150.0}) {
    PidMemory m;
    PidTrace t;
    pid.step(situation(100, 0, heading, 0.8), m, &t);
    EXPECT_EQ(t.mode, PidMode::beat) << heading;
    // ~beat angle off the wind, on the bow's side (the waypoint is on the wind line)
    EXPECT_NEAR(deg(t.course_rad), heading > 0 ? 57.0 : -57.0, 1e-9) << heading;
    EXPECT_GT(std::abs(deg(t.course_rad)), 45.0);
  }
}

TEST(SailingPid, AReachableWaypointIsSteeredAtDirectly) {
  const SailingPid pid;
  for (double wp : {70.0, -90.0, 135.0, 180.0}) {
    PidMemory m;
    PidTrace t;
    pid.step(situation(100, wp, wp + 5.0, 1.0), m, &t);
    EXPECT_EQ(t.mode, PidMode::direct) << wp;
    EXPECT_NEAR(deg(t.course_rad), wrap_pi(deg2rad(wp)) * 180.0 / kPi, 1e-9) << wp;
  }
}

TEST(SailingPid, FirstBeatGoesToTheWaypointsSideOfTheWindLine) {
  const SailingPid pid;
  PidMemory m;
  PidTrace t;
  // waypoint 30 deg right of the wind (cross = +50 m), bow on the left tack
  pid.step(situation(100, 30, -57, 0.8), m, &t);
  EXPECT_EQ(t.mode, PidMode::beat);
  EXPECT_EQ(m.tack_side, 1);
  EXPECT_NEAR(deg(t.course_rad), 57.0, 1e-9);
}

TEST(SailingPid, TackSwitchesAtTheCorridorEdge) {
  const SailingPid pid;
  const double w = pid.params().tack_half_width_m;
  // On the right-hand tack (+57), the waypoint 40 deg left of the wind: cross = -d sin 40
  const double d_inside = (w - 5.0) / std::sin(deg2rad(40.0)), d_outside = (w + 5.0) / std::sin(deg2rad(40.0));
  PidMemory in = sailing(57, 1), out = sailing(57, 1);
  PidTrace ti, to;
  pid.step(situation(d_inside, -40, 57, 0.8), in, &ti);
  pid.step(situation(d_outside, -40, 57, 0.8), out, &to);
  EXPECT_EQ(in.tack_side, 1);
  EXPECT_NEAR(deg(ti.course_rad), 57.0, 1e-9);
  EXPECT_EQ(out.tack_side, -1);
  EXPECT_NEAR(deg(to.course_rad), -57.0, 1e-9);
  EXPECT_NEAR(to.cross_track_m, -(w + 5.0), 1e-9);
}

TEST(SailingPid, LeavesTheBeatOnceTheOtherLaylineIsOverstood) {
  const SailingPid pid;
  // On the right-hand tack, the waypoint 60 deg left of the wind at 50 m: 3 deg past
  // the other tack's layline, 2.6 m: not yet (a gybe needs 20 m) ...
  PidMemory m = sailing(57, 1);
  PidTrace t;
  pid.step(situation(50, -60, 57, 0.8), m, &t);
  EXPECT_EQ(t.mode, PidMode::beat);
  // ... 85 deg left: 28 deg past, 23 m: go (straight at it, on the other tack)
  pid.step(situation(50, -85, 57, 0.8), m, &t);
  EXPECT_EQ(t.mode, PidMode::direct);
  EXPECT_NEAR(deg(t.course_rad), -85.0, 1e-9);
}

TEST(SailingPid, ShootsTheMarkWithinPinchDistance) {
  const SailingPid pid;
  const PidParams& p = pid.params();
  // on the right-hand tack (+57), the waypoint wp deg right of the wind, d m away:
  // within 15 m the course points up to s beta + asin(3.5 / d) when that is >= 35 deg
  const auto course = [&](double d, double wp) {
    PidMemory m = sailing(57, 1);
    PidTrace t;
    pid.step(situation(d, wp, 57, 0.8), m, &t);
    EXPECT_EQ(t.mode, PidMode::beat) << d << " " << wp;
    return deg(t.course_rad);
  };
  const double aim = 20.0 + deg(std::asin(p.aim_radius_m / 10.0));  // 40.5 deg
  ASSERT_LT(10.0, p.pinch_distance_m);
  EXPECT_NEAR(course(10.0, 20.0), aim, 1e-9);   // pinches to fetch it
  EXPECT_NEAR(course(20.0, 20.0), 57.0, 1e-9);  // farther than 15 m: the beat angle
  EXPECT_NEAR(course(10.0, 5.0), 57.0, 1e-9);   // would need 25.5 deg < 35: no pinch
  EXPECT_NEAR(course(10.0, 45.0), 57.0, 1e-9);  // aim 65.5 deg: never below the wind
  EXPECT_NEAR(course(p.aim_radius_m * 0.9, 20.0), 57.0, 1e-9);  // inside the aim radius
}

TEST(SailingPid, ChangesTackThroughTheWindOnlyWithSpeedElseGybes) {
  const SailingPid pid;
  // Beating on +57, the corridor edge asks for the other tack.
  const double d = (pid.params().tack_half_width_m + 10.0) / std::sin(deg2rad(40.0));
  PidMemory slow = sailing(57, 1), fast = sailing(57, 1);
  PidTrace ts, tf;
  const PidCommand cs = pid.step(situation(d, -40, 57, 0.6), slow, &ts);
  const PidCommand cf = pid.step(situation(d, -40, 57, 1.5), fast, &tf);
  // slow: bear away (clockwise from +57, through downwind), the long way round
  EXPECT_EQ(ts.manoeuvre, Manoeuvre::gybe);
  EXPECT_GT(cs.rudder_rad, 0.0);
  EXPECT_GT(ts.error_rad, kPi);
  // fast: tack, head up through the wind (anticlockwise)
  EXPECT_EQ(tf.manoeuvre, Manoeuvre::tack);
  EXPECT_LT(cf.rudder_rad, 0.0);
}

TEST(SailingPid, AStalledTackBecomesAGybe) {
  const SailingPid pid;
  PidMemory m = sailing(57, -1);
  m.beating = false;
  PidTrace t;
  // waypoint 70 deg left of the wind: the course -70 is across the wind; fast: tack
  pid.step(situation(80, -70, 57, 1.4), m, &t);
  ASSERT_EQ(t.manoeuvre, Manoeuvre::tack);
  // it stalls head to wind on the old side
  for (int k = 0; k < pid.params().tack_max_steps; ++k) pid.step(situation(80, -70, 12, 0.1), m, &t);
  EXPECT_EQ(t.manoeuvre, Manoeuvre::tack);
  pid.step(situation(80, -70, 12, 0.1), m, &t);
  EXPECT_EQ(t.manoeuvre, Manoeuvre::gybe);
  EXPECT_TRUE(m.tack_failed);
}

TEST(SailingPid, RudderTurnsTowardTheWaypoint) {
  const SailingPid pid;
  for (double off : {20.0, -20.0}) {  // waypoint off the bow, + = starboard, on a beam reach
    PidMemory m = sailing(90);
    const PidCommand c = pid.step(situation(100, 90 + off, 90, 1.0), m);
    EXPECT_GT(c.rudder_rad * off, 0.0) << off;  // + rudder turns to starboard
    EXPECT_LE(std::abs(c.rudder_rad), pid.params().rudder_limit_rad + 1e-12);
  }
  // going astern, the rudder is reversed
  PidMemory m = sailing(90);
  const PidCommand c = pid.step(situation(100, 110, 90, -0.3), m);
  EXPECT_LT(c.rudder_rad, 0.0);
}

TEST(SailingPid, TurnRateDampsTheRudder) {
  const SailingPid pid;
  PidMemory still = sailing(90), turning = sailing(70);  // the bow came 20 deg clockwise last period
  const PidCommand a = pid.step(situation(100, 110, 90, 1.0), still);
  const PidCommand b = pid.step(situation(100, 110, 90, 1.0), turning);
  EXPECT_LT(b.rudder_rad, a.rudder_rad);
}

TEST(SailingPid, SheetGrowsWithTheApparentWindAngle) {
  const SailingPid pid;
  double prev = -1.0;
  for (double a = 0.0; a <= 180.0; a += 5.0) {
    const double s = pid.sheet(deg2rad(a));
    EXPECT_GE(s, prev) << a;
    EXPECT_DOUBLE_EQ(s, pid.sheet(-deg2rad(a)));
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, pid.limits().max_sheet_rad);
    prev = s;
  }
  EXPECT_LT(pid.sheet(deg2rad(40)), pid.sheet(deg2rad(70)));
  EXPECT_LT(pid.sheet(deg2rad(70)), pid.sheet(deg2rad(150)));
  EXPECT_DOUBLE_EQ(pid.sheet(0.0), 0.0);  // head to wind: in
}

TEST(SailingPid, NoPropellerWithoutOneEvenInIrons) {
  PidLimits none;  // max_propeller_level 0
  PidLimits five;
  five.max_propeller_level = 5;
  const SailingPid a({}, none), b({}, five);
  PidMemory ma, mb;
  int used_a = 0, used_b = 0;
  for (int k = 0; k < 20; ++k) {  // head to wind, not moving
    used_a += a.step(situation(100, 0, 2, 0.0), ma).propeller != 0;
    used_b += b.step(situation(100, 0, 2, 0.0), mb).propeller != 0;
  }
  EXPECT_EQ(used_a, 0);
  EXPECT_GT(used_b, 0);
  // and a boat sailing fast never motors
  PidMemory mc = sailing(90);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(b.step(situation(100, 90, 90, 1.5), mc).propeller, 0);
}

TEST(SailingPid, WithACompassTheTrueWindEstimateIsLowPassed) {
  const SailingPid pid;
  // wind from compass 0, bow at compass 60 (60 deg clockwise of the wind), steady
  NavInput in = situation(100, 90, 60, 1.0);
  in.heading_rad = deg2rad(60.0);
  PidMemory with, without;
  PidTrace tw, to;
  for (int k = 0; k < 3; ++k) pid.step(in, with, &tw);
  EXPECT_NEAR(deg(tw.true_wind_angle_rad), -60.0, 1e-9);
  EXPECT_NEAR(deg(with.wind_from_rad), 0.0, 1e-9);
  // one step of the masthead swinging: the apparent wind 10 deg further aft
  NavInput gust = in;
  gust.awa_rad -= deg2rad(10.0);
  NavInput no_compass = gust;
  no_compass.heading_rad = std::numeric_limits<double>::quiet_NaN();
  pid.step(gust, with, &tw);
  pid.step(no_compass, without, &to);
  const double raw = std::abs(deg(to.true_wind_angle_rad) + 60.0), filtered = std::abs(deg(tw.true_wind_angle_rad) + 60.0);
  EXPECT_GT(raw, 5.0);
  EXPECT_LT(filtered, 0.25 * raw);
}

TEST(SailingPid, StepDoesNotDependOnAnythingButItsInputsAndMemory) {
  const SailingPid pid;
  PidMemory a, b;
  for (int k = 0; k < 10; ++k) {
    const NavInput in = situation(100 - k, 10.0 * k, 40, 0.5 + 0.05 * k);
    const PidCommand ca = pid.step(in, a), cb = pid.step(in, b);
    EXPECT_EQ(ca.rudder_rad, cb.rudder_rad);
    EXPECT_EQ(ca.sheet_rad, cb.sheet_rad);
  }
}

}  // namespace
}  // namespace brisa::agents
