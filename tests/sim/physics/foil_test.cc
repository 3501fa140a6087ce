#include "sim/physics/foil.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "core/units.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;

TEST(Foil, KeelAtLeewayPushesAgainstTheSideslip) {
  // boat going ahead and sliding to starboard: water comes from ahead and starboard
  FoilData d;
  foil_force(eboat().keel, -1.0, 0.0, Vec3(-2.0, -0.2, 0.0), d);
  EXPECT_LT(d.force.y(), 0.0);  // lateral resistance to port
  EXPECT_NEAR(rad2deg(d.alpha_rad), rad2deg(std::atan2(0.2, 2.0)), 1e-6);
  EXPECT_GT(d.cl, 0.0);
}

TEST(Foil, PositiveRudderPushesSternToPort) {
  // trailing edge to starboard (+20 deg), boat ahead at 2 m/s
  const double a = deg2rad(20.0);
  FoilData d;
  foil_force(eboat().rudder, -std::cos(a), std::sin(a), Vec3(-2.0, 0.0, 0.0), d);
  EXPECT_LT(d.force.y(), 0.0);  // stern to port -> bow to starboard
  EXPECT_LT(d.force.x(), 0.0);  // drag astern
  EXPECT_NEAR(rad2deg(d.alpha_rad), 20.0, 1e-9);
}

TEST(Foil, MagnitudeFollowsPaperEqs4And5) {
  // L = 0.5 rho V^2 A C_L, D = 0.5 rho V^2 A C_D at an exact table angle
  const Foil& f = eboat().keel;
  const double a = deg2rad(10.0), v = 1.5;
  FoilData d;
  foil_force(f, -1.0, 0.0, v * Vec3(-std::cos(a), -std::sin(a), 0.0), d);
  const double q = 0.5 * 997.0 * 0.23779 * v * v;
  const Vec3 e_d = d.flow.normalized();
  EXPECT_NEAR(d.force.dot(e_d), q * 0.1064, 1e-9);  // C_D(10 deg), spec §4.5
  EXPECT_NEAR((d.force - d.force.dot(e_d) * e_d).norm(), q * 0.2673, 1e-9);  // C_L(10 deg)
}

TEST(Foil, SpanwiseFlowDoesNotAct) {
  FoilData d;
  foil_force(eboat().keel, -1.0, 0.0, Vec3(0.0, 0.0, 3.0), d);
  EXPECT_EQ(d.force.norm(), 0.0);
}

TEST(Foil, SailCloseHauledDrivesForwardAndHeels) {
  // wind from 45 deg on starboard, boom 15 deg to port (leeward)
  const BoatModel& m = eboat();
  const double b = deg2rad(-15.0);
  const Vec3 wind = 6.0 * Vec3(-std::cos(deg2rad(45.0)), -std::sin(deg2rad(45.0)), 0.0);
  FoilData d;
  foil_force(m.sail, -std::cos(b), std::sin(b), wind, d);
  EXPECT_GT(d.force.x(), 0.0);  // drive
  EXPECT_LT(d.force.y(), 0.0);  // pushed to port (leeward)
}

TEST(Foil, HeeledFlowComponentAlongTheSpanIsIgnored) {
  // a heeled sail sees part of the wind along its mast: only the deck-plane part acts
  FoilData flat, tilted;
  foil_force(eboat().sail, -1.0, 0.0, Vec3(-1.0, -4.0, 0.0), flat);
  foil_force(eboat().sail, -1.0, 0.0, Vec3(-1.0, -4.0, 2.5), tilted);
  EXPECT_EQ(flat.force, tilted.force);
}

TEST(Foil, LiftSideFlipsWithTheFlowSide) {
  FoilData a, b;
  foil_force(eboat().keel, -1.0, 0.0, Vec3(-2.0, -0.2, 0.0), a);
  foil_force(eboat().keel, -1.0, 0.0, Vec3(-2.0, 0.2, 0.0), b);
  EXPECT_NEAR(a.force.y(), -b.force.y(), 1e-12);
  EXPECT_NEAR(a.force.x(), b.force.x(), 1e-12);
}

TEST(Foil, ForceIsContinuousThroughNinetyDegrees) {
  FoilData lo, hi;
  const Foil& f = eboat().keel;
  const double e = 1e-7;
  foil_force(f, -1.0, 0.0, Vec3(-std::cos(kPi / 2 - e), -std::sin(kPi / 2 - e), 0.0), lo);
  foil_force(f, -1.0, 0.0, Vec3(-std::cos(kPi / 2 + e), -std::sin(kPi / 2 + e), 0.0), hi);
  EXPECT_NEAR((lo.force - hi.force).norm(), 0.0, 1e-4);
}

TEST(Foil, FourLanesMatchOneFoilAtATime) {
  // foil_forces (the physics step) against foil_force, over random flows and chords
  const Foil* foils[3] = {&eboat().sail, &eboat().rudder, &eboat().keel};
  const FoilCoefficients* coeffs[4] = {&foils[0]->coeffs, &foils[1]->coeffs, &foils[2]->coeffs, &foils[2]->coeffs};
  const Double4 k{foils[0]->half_rho_area, foils[1]->half_rho_area, foils[2]->half_rho_area, 0.0};
  Rng rng(11);
  for (int it = 0; it < 2000; ++it) {
    Double4 cx, cy, vx, vy;
    for (int j = 0; j < 4; ++j) {
      const double a = rng.uniform(-kPi, kPi);
      cx[j] = std::cos(a);
      cy[j] = std::sin(a);
      vx[j] = it % 100 == 0 ? 0.0 : rng.uniform(-8.0, 8.0);  // also a still flow
      vy[j] = it % 100 == 0 ? 0.0 : rng.uniform(-8.0, 8.0);
    }
    const FoilLanes f = foil_forces(coeffs, k, cx, cy, vx, vy);
    for (int j = 0; j < 3; ++j) {
      FoilData d;
      foil_force(*foils[j], cx[j], cy[j], Vec3(vx[j], vy[j], 0.0), d);
      EXPECT_NEAR(f.alpha[j], d.alpha_rad, 1e-14);
      EXPECT_NEAR(f.fx[j], d.force.x(), 1e-12 * (1.0 + d.force.norm()));
      EXPECT_NEAR(f.fy[j], d.force.y(), 1e-12 * (1.0 + d.force.norm()));
    }
    EXPECT_EQ(f.fx[3], 0.0);  // idle lane
    EXPECT_EQ(f.fy[3], 0.0);
  }
}

}  // namespace
}  // namespace brisa
