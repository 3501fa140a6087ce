#include "sim/physics/dynamics.h"

#include <gtest/gtest.h>

#include "core/rotation.h"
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

}  // namespace
}  // namespace brisa
