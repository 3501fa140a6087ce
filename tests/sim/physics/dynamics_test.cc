#include "sim/physics/dynamics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.h"
#include "sim/fields/waves.h"
#include "sim/physics/step.h"
#include "sim/simulator.h"
#include "core/units.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;
using testing::wind_world;

TEST(Dynamics, WindAtTheSailFollowsTheShearProfile) {
  const World w = wind_world(12.0, 90.0);
  BoatState s = initial_state(eboat(), {}, 0);
  StepData d;
  forward(eboat(), w, s, d);
  const double h = -(s.eta[2] + d.R.row(2).dot(d.sail.point));
  EXPECT_GT(h, 1.5);  // CE ~1.9 m above the water
  EXPECT_TRUE(d.wind_at_ce_n.isApprox(w.wind.at_height(h), 1e-12));
  EXPECT_LT(d.wind_at_ce_n.norm(), w.wind.speed_ref());  // below the 10 m reference speed
}

TEST(Dynamics, CapsizedSailUnderwaterNeverSeesReversedWind) {
  const World w = wind_world(20.0, 90.0);
  BoatState s = initial_state(eboat(), {}, 0);
  s.eta[3] = deg2rad(175.0);  // upside down: the centre of effort is under water
  StepCache c;
  prepare_step_cache(eboat(), w, s, c);
  s.eta[3] = deg2rad(179.0);  // a later RK4 stage of the same step
  StepData d;
  forward(eboat(), w, s, c, d);
  EXPECT_GE(d.wind_at_ce_n.dot(w.wind.velocity_ref_n), 0.0);
}

// The RK4 stages take their sines and cosines by angle addition from the
// step start's (near_angles() in dynamics.cc, |change| <= 0.1 rad; beyond,
// fast_sincos): the rotation and the boom's direction as from the angles
// themselves, to rounding.
TEST(Dynamics, StageAnglesByAdditionMatchTheDirectOnes) {
  const World w = wind_world(12.0, 90.0);
  BoatState s0 = initial_state(eboat(), {}, 0);
  s0.eta.tail<3>() << 0.3, -0.1, 2.5;
  s0.boom_rad = 0.6;
  StepCache c0;
  prepare_step_cache(eboat(), w, s0, c0);
  for (const double delta : {0.0, 1e-6, 1e-3, 0.03, -0.07, 0.0999, 0.15, -0.6}) {
    BoatState s = s0;
    s.eta.tail<3>() += Vec3(delta, -0.5 * delta, 0.8 * delta);
    s.boom_rad += -delta;
    StepData near, direct;
    forward(eboat(), w, s, c0, near);  // a stage of the step that started at s0
    forward(eboat(), w, s, direct);    // its own trig
    const Mat3 exact = rzyx(s.eta[3], s.eta[4], s.eta[5]);
    EXPECT_LT((near.R - exact).cwiseAbs().maxCoeff(), 2e-15) << delta;
    EXPECT_LT((near.R - direct.R).cwiseAbs().maxCoeff(), 2e-15) << delta;
    EXPECT_LT((near.sail.point - direct.sail.point).cwiseAbs().maxCoeff(), 4e-15) << delta;
  }
}

TEST(Dynamics, TotalIsTheSumOfTheTerms) {
  const World w = wind_world(15.0, 60.0);
  BoatState s = initial_state(eboat(), {}, 0);
  s.nu << 1.5, 0.2, 0.05, 0.1, -0.05, 0.2;
  s.rudder_rad = 0.2;
  s.boom_rad = -0.5;
  s.sheet_limit_rad = 0.6;
  s.propeller_level = 2;
  StepData d;
  forward(eboat(), w, s, d);
  const ForceTerms& f = d.tau;
  const Vec6 sum = f.gravity + f.buoyancy + f.hull_damping + f.rigid_body_coriolis + f.added_mass_coriolis +
                   f.current_inertia + f.sail + f.rudder + f.keel + f.propeller + f.windage;
  EXPECT_TRUE(f.total.isApprox(sum, 1e-12));
  EXPECT_TRUE(((eboat().m_rb + eboat().m_a) * d.nu_dot).isApprox(f.total, 1e-9));
  EXPECT_NEAR(f.propeller[0], eboat().thrust(2), 1e-12);
}

// The terms whose sign no other test pins (found by flipping each one in a
// mutation review): each of these fails when its term's sign is flipped.

// Strip buoyancy takes the depth below the local surface (paper Fig. 9): a
// boat at rest in a long swell heaves with it, in phase.
TEST(Dynamics, TheHullHeavesInPhaseWithASwell) {
  World w;
  w.waves.n = 1;
  const double omega = kTwoPi / 8.0;  // an 8 s swell from the north, 0.2 m amplitude, linear
  w.waves.a[0] = 0.2;
  w.waves.omega[0] = omega;
  w.waves.kn[0] = -omega * omega / 9.81;
  Simulator sim(eboat(), w);
  sim.reset(initial_state(eboat(), {}, 0));
  const double z0 = sim.state().eta[2];
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (int i = 0; i < 4000; ++i) {
    sim.step({});
    if (i < 1600) continue;  // 16 s to settle
    const BoatState& s = sim.state();
    const double up = z0 - s.eta[2], zeta = elevation(w.waves, s.eta[0], s.eta[1], s.time_s);
    sxy += up * zeta, sxx += up * up, syy += zeta * zeta;
  }
  const double correlation = sxy / std::sqrt(sxx * syy);
  EXPECT_GT(correlation, 0.95);
  EXPECT_GT(std::sqrt(sxx / syy), 0.8);  // and by about the swell's height
}

// In a uniform current, with the air moving along with the water, a boat
// manoeuvres as in still water, carried by the current (Fossen 2021, §10.3:
// the relative-velocity form, with its M_A nu_c_dot term for a rotating body).
TEST(Dynamics, AUniformCurrentCarriesATurningBoat) {
  const Vec3 current(0.4, -0.3, 0.0);
  World still, moving;
  still.wind.shear_exponent = moving.wind.shear_exponent = 0.0;  // uniform air
  moving.current.velocity_n = current;
  moving.wind.velocity_ref_n = current;
  const Actuation turn{deg2rad(30.0), 0.0, 3};
  BoatState a = initial_state(eboat(), {}, 0), b = a;
  b.nu.head<3>() = rzyx(b.eta[3], b.eta[4], b.eta[5]).transpose() * current;  // at rest in the water, as a
  StepData d;
  for (int i = 0; i < 3000; ++i) {
    step(eboat(), still, turn, 0.01, a, d);
    step(eboat(), moving, turn, 0.01, b, d);
  }
  EXPECT_GT(std::abs(wrap_pi(a.eta[5])), 1.0);  // it has turned
  const Vec3 carried = b.eta.head<3>() - current * b.time_s;
  EXPECT_LT((carried - a.eta.head<3>()).norm(), 1e-5);
  EXPECT_LT((b.eta.tail<3>() - a.eta.tail<3>()).cwiseAbs().maxCoeff(), 1e-7);
}

// No external force or moment: the world-frame linear momentum R (M nu)_v of
// the free body is constant, which fixes the sign of the Coriolis terms
// (their work is zero either way; the energy test cannot).
TEST(Dynamics, AFreeBodyKeepsItsWorldMomentum) {
  const BoatModel m = testing::free_body();
  const Mat6 mm = m.m_rb + m.m_a;
  BoatState s = initial_state(m, {}, 0);
  s.eta[2] = -10.0;
  s.nu << 1.0, 0.3, -0.2, 0.4, -0.3, 0.6;
  const auto momentum = [&](const BoatState& x) {
    return Vec3(rzyx(x.eta[3], x.eta[4], x.eta[5]) * (mm * x.nu).head<3>());
  };
  const Vec3 p0 = momentum(s);
  StepData d;
  for (int i = 0; i < 1000; ++i) step(m, World{}, {}, 0.01, s, d);
  EXPECT_GT((s.nu.tail<3>() - Vec3(0.4, -0.3, 0.6)).norm(), 0.1);  // it tumbled
  EXPECT_LT((momentum(s) - p0).norm(), 1e-6 * p0.norm());
}

// The boom's weight swings it to the low side: heeled to starboard, a free
// boom accelerates to starboard (+).
TEST(Dynamics, AHeeledBoatsBoomSwingsToTheLowSide) {
  for (const double heel_deg : {20.0, -20.0}) {
    BoatState s = initial_state(eboat(), {}, 0);
    s.eta[3] = deg2rad(heel_deg);
    s.sheet_limit_rad = deg2rad(90.0);  // eased: the boom is free
    StepData d;
    forward(eboat(), World{}, s, d);
    EXPECT_EQ(d.boom_moment_aero, 0.0);
    EXPECT_GT(heel_deg * d.boom_moment_gravity, 0.0) << heel_deg;
    EXPECT_GT(heel_deg * d.boom_accel, 0.0) << heel_deg;
  }
}

// Within a step, the sail's wind follows the shear profile as the sail's
// height changes (a linear expansion about the step start's height): the
// flow the sail sees at a stage 0.1 m higher is the profile's there.
TEST(Dynamics, TheSailsStageWindFollowsTheShearWithHeight) {
  World w = wind_world(12.0, 270.0);
  w.wind.shear_exponent = 0.14;
  const BoatState s0 = initial_state(eboat(), {}, 0);
  StepCache c0;
  prepare_step_cache(eboat(), w, s0, c0);
  BoatState s = s0;
  s.eta[2] -= 0.1;  // 0.1 m higher at a later stage
  StepData staged, fresh, start;
  forward(eboat(), w, s, c0, staged);
  forward(eboat(), w, s, fresh);
  forward(eboat(), w, s0, c0, start);
  const double change = (fresh.sail.flow - start.sail.flow).norm();
  EXPECT_GT(change, 0.005);  // the profile's change over 0.1 m at ~2 m
  EXPECT_LT((staged.sail.flow - fresh.sail.flow).norm(), 0.1 * change);  // the expansion's second order: 2.4 %
}

}  // namespace
}  // namespace brisa
