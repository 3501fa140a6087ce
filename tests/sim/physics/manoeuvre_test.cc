// The "Done when" manoeuvres of the simulation core (float, motor runs,
// turning circles, sailing, heel), each against the paper's figures.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/physics/hydrostatics.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;
using testing::hold_heading;
using testing::run;
using testing::wind_world;

constexpr double kDt = 0.01;
constexpr int kSteps30s = 3000;

// Independent draft: bisection on the exact segment-area formula for
// sum of strip buoyancy = weight (level boat).
double level_draft() {
  const BoatModel& m = eboat();
  const double r = m.strip_radius_m;
  double lo = 0.0, hi = r;
  for (int i = 0; i < 100; ++i) {
    const double h = 0.5 * (lo + hi);
    const double b = m.n_strips * m.rho_g_water * m.strip_length_m * segment_area(r, h);
    (b < m.mass_kg * m.gravity ? lo : hi) = h;
  }
  return 0.5 * (lo + hi);  // keel point depth = body-origin depth (grid at z = 0)
}

TEST(Float, SettlesAtHydrostaticEquilibriumFromADisturbance) {
  Simulator sim(eboat(), World{});
  BoatState s = initial_state(eboat(), {}, 0);
  s.eta[2] -= 0.05;               // dropped 5 cm too high
  s.eta[3] = deg2rad(5.0);        // and heeled 5 deg
  sim.reset(s);
  for (int i = 0; i < kSteps30s; ++i) sim.step({});
  const BoatState& e = sim.state();
  EXPECT_LT(std::abs(e.nu[2]), 1e-3);                 // heave rate < 1 mm/s
  EXPECT_LT(std::abs(rad2deg(e.eta[3])), 0.5);
  EXPECT_LT(std::abs(rad2deg(e.eta[4])), 0.5);
  EXPECT_NEAR(e.eta[2], level_draft(), 2e-3);         // the boat file's equilibrium
  EXPECT_NEAR(level_draft(), 0.094, 0.002);           // spec §1.5: ~0.094 m below still water
}

TEST(Float, StaysAtRestWhenStartedAtEquilibrium) {
  Simulator sim(eboat(), World{});
  sim.reset(initial_state(eboat(), {}, 0));
  const double z0 = sim.state().eta[2];
  for (int i = 0; i < kSteps30s; ++i) sim.step({});
  EXPECT_LT(std::abs(sim.state().nu[2]), 1e-4);
  EXPECT_NEAR(sim.state().eta[2], z0, 1e-4);
}

struct MotorRun {
  double steady_mps;
  double t95_s;
};

MotorRun motor_run(int level) {
  std::vector<double> u;
  run(World{}, 6000, [&](const Simulator& sim, Actuation& a) {
    a.propeller = level;
    u.push_back(sim.state().nu[0]);
  });
  const double steady = u.back();
  double t95 = -1.0;
  for (std::size_t i = 0; i < u.size(); ++i)
    if (std::abs(u[i]) >= 0.95 * std::abs(steady)) {
      t95 = static_cast<double>(i) * kDt;
      break;
    }
  return {steady, t95};
}

TEST(Motor, SteadySpeedsAndAccelerationMatchPaperFig20) {
  std::vector<MotorRun> runs;
  for (int level = 1; level <= 5; ++level) runs.push_back(motor_run(level));
  EXPECT_GE(runs[4].steady_mps, 3.0);  // paper: ~3.5 m/s at level 5
  EXPECT_LE(runs[4].steady_mps, 4.0);
  EXPECT_GE(runs[0].steady_mps, 0.9);
  EXPECT_LE(runs[0].steady_mps, 1.8);
  for (int i = 1; i < 5; ++i) EXPECT_GT(runs[i].steady_mps, runs[i - 1].steady_mps) << "level " << i + 1;
  EXPECT_LE(runs[4].t95_s, 15.0);  // paper: ~10 s at level 5
  EXPECT_GT(runs[0].t95_s, runs[4].t95_s);  // paper: ~20 s at level 1
}

TEST(Motor, AsternIsSlowerThanAhead) {
  const MotorRun back = motor_run(-5), ahead = motor_run(5);
  EXPECT_LT(back.steady_mps, -0.3);
  EXPECT_LT(std::abs(back.steady_mps), ahead.steady_mps);
}

struct Circle {
  double heading_change_rad;
  double diameter_m;
};

Circle turning_circle(double rudder_deg) {
  double n_min = 1e9, n_max = -1e9, e_min = 1e9, e_max = -1e9, unwrapped = 0.0, prev = 0.0;
  int i = 0;
  run(World{}, 6000, [&](const Simulator& sim, Actuation& a) {
    a.propeller = 5;
    a.rudder_rad = deg2rad(rudder_deg);
    const BoatState& s = sim.state();
    unwrapped += wrap_pi(s.eta[5] - prev);
    prev = s.eta[5];
    if (++i > 3000) {  // steady turn: last 30 s
      n_min = std::min(n_min, s.eta[0]);
      n_max = std::max(n_max, s.eta[0]);
      e_min = std::min(e_min, s.eta[1]);
      e_max = std::max(e_max, s.eta[1]);
    }
  });
  return {unwrapped, 0.5 * ((n_max - n_min) + (e_max - e_min))};
}

TEST(Turning, RudderSignsAndDiameterMatchPaperFig21) {
  const Circle stbd = turning_circle(60.0), port = turning_circle(-60.0);
  EXPECT_GT(stbd.heading_change_rad, kTwoPi);   // +60 deg: heading increases (starboard)
  EXPECT_LT(port.heading_change_rad, -kTwoPi);  // -60 deg: to port
  EXPECT_LE(stbd.diameter_m, 10.0);             // "a circle of about the boat's size"
  EXPECT_LE(port.diameter_m, 10.0);
  EXPECT_NEAR(stbd.diameter_m / port.diameter_m, 1.0, 0.05);
}

// Steady sailing on a held heading (north); returns mean velocity over ground.
Vec2 sail_steady(double kn, double wind_from_deg, double sheet_deg, int steps = 9000) {
  Vec2 sum = Vec2::Zero();
  int n = 0;
  run(wind_world(kn, wind_from_deg), steps, [&](const Simulator& sim, Actuation& a) {
    a.sheet_rad = deg2rad(sheet_deg);
    a.rudder_rad = hold_heading(sim.state(), 0.0);
    if (++n > steps / 2) sum += sim.data().eta_dot.head<2>();
  });
  return sum / (n - steps / 2);
}

double best_over_sheets(double kn, double wind_from_deg, const Vec2& along) {
  double best = -1e9;
  for (double sheet : {15.0, 30.0, 45.0, 60.0, 75.0})
    best = std::max(best, sail_steady(kn, wind_from_deg, sheet).dot(along));
  return best;
}

TEST(Sailing, BeamReachAt12Knots) {
  const double speed = best_over_sheets(12.0, 90.0, Vec2(1.0, 0.0));
  EXPECT_GE(speed, 1.0);
  EXPECT_LE(speed, 3.5);
}

TEST(Sailing, CloseHauledMakesProgressTowardTheWind) {
  // wind from 045 (starboard bow), boat heading 000: TWA 45 deg
  const Vec2 toward_wind(std::cos(deg2rad(45.0)), std::sin(deg2rad(45.0)));
  EXPECT_GT(best_over_sheets(12.0, 45.0, toward_wind), 0.2);
}

TEST(Sailing, HeadToWindMakesNoSustainedProgressUpwind) {
  // wind from dead ahead: the no-go zone
  double best = -1e9;
  for (double sheet : {15.0, 30.0, 45.0, 60.0, 75.0})
    best = std::max(best, sail_steady(12.0, 0.0, sheet).x());
  EXPECT_LT(best, 0.05);
}

double steady_heel_deg(double kn) {
  double max_roll = 0.0;
  const Simulator sim = run(wind_world(kn, 90.0), 6000, [&](const Simulator& s, Actuation& a) {
    a.sheet_rad = 0.0;  // sail sheeted in: beam wind perpendicular to the sail plane (paper Fig. 24)
    a.rudder_rad = hold_heading(s.state(), 0.0);
    max_roll = std::max(max_roll, std::abs(s.state().eta[3]));
  });
  EXPECT_LT(rad2deg(max_roll), 60.0) << kn << " kn";
  return std::abs(rad2deg(sim.state().eta[3]));
}

TEST(Heel, GrowsWithWindAndDoesNotCapsizeAt30Knots) {
  const double h0 = steady_heel_deg(0.0), h20 = steady_heel_deg(20.0), h25 = steady_heel_deg(25.0),
               h30 = steady_heel_deg(30.0);
  EXPECT_LT(h0, 0.1);
  EXPECT_GT(h20, h0 + 1.0);
  EXPECT_GT(h25, h20);
  EXPECT_GT(h30, h25);
  EXPECT_LT(h30, 60.0);
}

TEST(Heel, WindFromStarboardHeelsToPort) {
  const Simulator sim = run(wind_world(20.0, 90.0), 3000, [&](const Simulator& s, Actuation& a) {
    a.rudder_rad = hold_heading(s.state(), 0.0);
  });
  EXPECT_LT(sim.state().eta[3], deg2rad(-1.0));  // roll < 0: port side down
}

}  // namespace
}  // namespace brisa
