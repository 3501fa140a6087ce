// Speed log: surge through the water (relative to the current).
#include "sim/sensors/speed_log.h"

#include <gtest/gtest.h>

#include "core/units.h"
#include "sensor_fixture.h"

namespace brisa {
namespace {

using test::rotation_of;
using test::still_state;

TEST(SensorSpeedLogTest, SurgeIsRelativeToTheCurrent) {
  World w;
  w.current.set_to(0.5, 0.0);  // current going north
  BoatState s = still_state();
  s.nu[0] = 2.0;
  EXPECT_NEAR(surge_through_water(w, s, rotation_of(s)), 1.5, 1e-12);  // with the current
  s = still_state(deg2rad(180.0));
  s.nu[0] = 2.0;
  EXPECT_NEAR(surge_through_water(w, s, rotation_of(s)), 2.5, 1e-12);  // against it
  s = still_state(deg2rad(90.0));
  s.nu[0] = 2.0;
  EXPECT_NEAR(surge_through_water(w, s, rotation_of(s)), 2.0, 1e-12);  // across it
}

}  // namespace
}  // namespace brisa
