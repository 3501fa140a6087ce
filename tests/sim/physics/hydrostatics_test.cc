#include "sim/physics/hydrostatics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/units.h"
#include "sim/model/boat_model.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;

TEST(Hydrostatics, SegmentAreaLimits) {
  EXPECT_DOUBLE_EQ(segment_area(0.4, 0.0), 0.0);
  EXPECT_NEAR(segment_area(0.4, 0.4), 0.5 * kPi * 0.16, 1e-12);  // half disc
}

TEST(Hydrostatics, SegmentAreaPolynomialMatchesExactFormula) {
  // the fit's error is 1.2e-15 (scripts/fit_segment_area.py); the old table's was 9e-10
  double worst = 0.0;
  for (int i = 0; i <= 10000; ++i) {
    const double u = i / 10000.0;
    worst = std::max(worst, std::abs(segment_area_ratio(u) - segment_area(1.0, u)));
  }
  EXPECT_LT(worst, 3e-15);
  // near u = 0 it is (4 sqrt 2 / 3) u^(3/2) (1 - 0.15 u + ...): relative accuracy holds there too
  for (const double u : {1e-12, 1e-8, 1e-4}) {
    EXPECT_NEAR(segment_area_ratio(u) / (4.0 * std::sqrt(2.0) / 3.0 * u * std::sqrt(u)), 1.0, 0.2 * u + 1e-14);
  }
}

TEST(Hydrostatics, MaxStripForceMatchesSpec) {
  // spec §2.2: 0.2513 m^2 x 1.2 m x g x 997 per fully immersed strip (2951 N at g = 9.815)
  EXPECT_NEAR(strip_buoyancy(eboat(), 0.0), 0.5 * kPi * 0.16 * 1.2 * 9.81 * 997.0, 1e-6);
  EXPECT_EQ(strip_buoyancy(eboat(), -0.4), 0.0);
}

TEST(Hydrostatics, EquilibriumBalancesWeightAndFloatsLevel) {
  const BoatModel& m = eboat();
  const Vec3 eq = hydrostatic_equilibrium(m);
  const Vec3 r = hydrostatic_residual(m, eq[0], eq[1], eq[2]);
  EXPECT_LT(r.norm(), 1e-6 * m.mass_kg * m.gravity);
  EXPECT_LT(std::abs(rad2deg(eq[1])), 0.1);
  EXPECT_LT(std::abs(rad2deg(eq[2])), 0.1);
  const HydrostaticSolution sol = solve_hydrostatic_equilibrium(m);
  EXPECT_TRUE(sol.converged);
  EXPECT_LT(sol.residual, 1e-9 * m.mass_kg * m.gravity);
  EXPECT_EQ(sol.z_phi_theta, eq);
  EXPECT_DOUBLE_EQ(sol.residual, hydrostatic_residual(m, eq[0], eq[1], eq[2]).norm());
}

TEST(Hydrostatics, AnUnbalancedBoatIsReportedNotConverged) {
  // all the weight 3 m off the grid's centre, forward and to starboard: the
  // solve from upright ends without balance and says so (load_boat refuses it)
  BoatParams p = eboat().params;
  for (auto& e : p.mass_elements) e.cg_m += Vec3(3.0, 3.0, 0.0);
  const BoatModel off = compile_boat_model(p);
  const HydrostaticSolution sol = solve_hydrostatic_equilibrium(off);
  EXPECT_FALSE(sol.converged);
  const Vec3& x = sol.z_phi_theta;
  EXPECT_DOUBLE_EQ(sol.residual, hydrostatic_residual(off, x[0], x[1], x[2]).norm());
  EXPECT_GT(sol.residual, 1e-9 * off.mass_kg * off.gravity);
}

TEST(Hydrostatics, YarasGridOnTheBodyOriginTrimsByTheStern) {
  // docs/boat.md: Yara centres the strip grid on the base_link origin (x = 0)
  // instead of under the CG; the boat then floats stern down.
  BoatParams p = eboat().params;
  p.hydrostatics.grid_center_m.x() = 0.0;
  const BoatModel yara = compile_boat_model(p);
  const Vec3 eq = hydrostatic_equilibrium(yara);
  std::printf("grid on the body origin: trim %.2f deg (pitch, + = bow up)\n", rad2deg(eq[2]));
  EXPECT_LT(hydrostatic_residual(yara, eq[0], eq[1], eq[2]).norm(), 1e-6 * yara.mass_kg * yara.gravity);
  EXPECT_GT(rad2deg(eq[2]), 1.0);  // stern down, bow up
  EXPECT_LT(rad2deg(eq[2]), 1.6);
}

TEST(Hydrostatics, HeelProducesARightingMoment) {
  const BoatModel& m = eboat();
  const Vec3 eq = hydrostatic_equilibrium(m);
  for (double deg : {5.0, 20.0, 45.0, 70.0}) {
    const double k = hydrostatic_residual(m, eq[0], deg2rad(deg), eq[2])[1];
    EXPECT_LT(k, 0.0) << deg << " deg";  // starboard down -> moment to port (negative K)
  }
}

TEST(Hydrostatics, BowDownProducesAPitchUpMoment) {
  const BoatModel& m = eboat();
  const Vec3 eq = hydrostatic_equilibrium(m);
  EXPECT_GT(hydrostatic_residual(m, eq[0], eq[1], deg2rad(-3.0))[2], 0.0);
}

TEST(Hydrostatics, FourLaneAreaMatchesOneLane) {
  // segment_area_ratio on lanes (the physics step) against the double form, ends included
  for (int i = -20; i <= 1220; ++i) {
    const double u = i / 1200.0;
    const Double4 a = segment_area_ratio(Double4{u, u * u, 1.0 - u, 0.5 * u});
    EXPECT_NEAR(a[0], segment_area_ratio(u), 1e-15);
    EXPECT_NEAR(a[1], segment_area_ratio(u * u), 1e-15);
    EXPECT_NEAR(a[2], segment_area_ratio(1.0 - u), 1e-15);
    EXPECT_NEAR(a[3], segment_area_ratio(0.5 * u), 1e-15);
  }
  const Double4 ends = segment_area_ratio(Double4{0.0, -1.0, 2.0, std::nan("")});
  EXPECT_EQ(ends[0], 0.0);
  EXPECT_EQ(ends[1], 0.0);
  EXPECT_NEAR(ends[2], 0.5 * kPi, 1e-15);  // clamped: the half disc
  EXPECT_EQ(ends[3], 0.0);                 // NaN: dry, never NaN
  EXPECT_EQ(segment_area_ratio(2.0), segment_area_ratio(1.0));
}

}  // namespace
}  // namespace brisa
