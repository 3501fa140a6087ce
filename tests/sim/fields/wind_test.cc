#include "sim/fields/wind.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "support/eboat.h"

namespace brisa {
namespace {

TEST(WindField, FromWestBlowsTowardEast) {
  WindField w;
  w.set_from(5.0, deg2rad(270.0));  // meteorological: comes FROM the west
  EXPECT_NEAR(w.velocity_ref_n.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.velocity_ref_n.y(), 5.0, 1e-12);  // goes east
}

TEST(WindField, PowerLawShear) {
  WindField w;
  w.set_from(10.0, 0.0);
  EXPECT_DOUBLE_EQ(w.shear_factor(10.0), 1.0);
  EXPECT_NEAR(w.shear_factor(2.0), std::pow(0.2, 0.11), 1e-12);
  EXPECT_EQ(w.shear_factor(-1.0), w.shear_factor(WindField::kMinHeight));  // floor
  w.shear_exponent = 0.0;
  EXPECT_EQ(w.shear_factor(0.5), 1.0);
}

TEST(WindField, ShearFactorsAreShearFactorAtBothHeights) {
  WindField w;
  for (const double h : {-1.0, 0.05, 0.3, 1.9, 2.7, 10.0, 25.0}) {
    const auto f = w.shear_factors(h, 1.3 * h + 0.2);
    EXPECT_NEAR(f[0], w.shear_factor(h), 1e-15 * w.shear_factor(h)) << h;  // the floor included
    EXPECT_NEAR(f[1], w.shear_factor(1.3 * h + 0.2), 1e-15 * w.shear_factor(1.3 * h + 0.2)) << h;
  }
  w.shear_exponent = 0.0;
  EXPECT_EQ(w.shear_factors(0.5, 3.0), (std::array<double, 2>{1.0, 1.0}));
}

TEST(CurrentField, ToEastCarriesAFloatingBoatEast) {
  World w;
  w.current.set_to(0.5, deg2rad(90.0));  // oceanographic: goes TO the east
  EXPECT_NEAR(w.current.velocity_n.y(), 0.5, 1e-12);
  BoatModel m = testing::eboat();
  m.windage_x = m.windage_y = 0.0;  // still air would hold it back (windage)
  Simulator sim(m, w);
  sim.reset(initial_state(m, {}, 0));
  for (int i = 0; i < 6000; ++i) sim.step({});
  const Vec3 ground = sim.data().eta_dot.head<3>();
  EXPECT_NEAR(ground.y(), 0.5, 0.02);  // drifts with the water
  EXPECT_NEAR(ground.x(), 0.0, 0.02);
}

}  // namespace
}  // namespace brisa
