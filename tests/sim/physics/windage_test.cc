// Windage: air drag of hull and rig per body axis at the centre of windage
// (docs/equations.md #32; Fossen 2021 §10.1).
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "sim/physics/dynamics.h"
#include "support/eboat.h"

namespace brisa {
namespace {

StepData forces_at_rest(double wind_mps, double from_deg) {
  const BoatModel& m = testing::eboat();
  World w;
  w.wind.set_from(wind_mps, deg2rad(from_deg));
  const BoatState s = initial_state(m, {0.0, 0.0, 0.0, 0.0}, 1);  // heading north, at rest
  StepData d;
  forward(m, w, s, d);
  return d;
}

TEST(Windage, HeadWindPushesAsternWithTheFrontalArea) {
  const BoatModel& m = testing::eboat();
  const StepData d = forces_at_rest(10.0, 0.0);
  const double height = -(initial_state(m, {}, 1).eta[2] + m.windage_point.z());  // above still water (level)
  const double v = 10.0 * std::pow(height / 10.0, 0.11);  // sheared to the centre of windage
  const auto& p = m.params.windage;
  EXPECT_NEAR(d.tau.windage[0], -0.5 * 1.201 * p.drag_coefficient * p.frontal_area_m2 * v * v, 0.02);
  EXPECT_NEAR(d.tau.windage[1], 0.0, 1e-6);
  EXPECT_LT(d.tau.windage[0], -5.0);  // tens of newtons at 10 m/s, not a rounding error
}

TEST(Windage, BeamWindUsesTheLateralAreaAndHeelsToLeeward) {
  const BoatModel& m = testing::eboat();
  const StepData head = forces_at_rest(10.0, 0.0), beam = forces_at_rest(10.0, 90.0);  // from starboard
  const auto& p = m.params.windage;
  EXPECT_LT(beam.tau.windage[1], 0.0);  // pushed to port
  EXPECT_NEAR(beam.tau.windage[1] / head.tau.windage[0], p.lateral_area_m2 / p.frontal_area_m2, 1e-3);
  EXPECT_LT(beam.tau.windage[3], 0.0);  // centre above the origin: rolls to port (leeward)
}

TEST(Windage, IsPartOfTheTotal) {
  const StepData d = forces_at_rest(8.0, 45.0);
  const ForceTerms& f = d.tau;
  const Vec6 sum = f.gravity + f.buoyancy + f.hull_damping + f.rigid_body_coriolis + f.added_mass_coriolis +
                   f.current_inertia + f.sail + f.rudder + f.keel + f.propeller + f.windage;
  EXPECT_LT((sum - f.total).norm(), 1e-9 * f.gravity.norm());
}

}  // namespace
}  // namespace brisa
