// The physics step never allocates: a counting global operator new (for
// this test binary) sees no allocation across thousands of steps, with waves;
// nor do the sensor suite with the ray scanner and the collision check.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "sim/sensors/sensor_suite.h"
#include "sim/world/collision.h"
#include "support/eboat.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace brisa {
namespace {

TEST(NoAllocation, PhysicsStepWithWavesAndWind) {
  World w = testing::wind_world(14.0, 80.0);
  WaveSpectrumParams p;
  p.significant_height_m = 0.3;
  p.peak_period_s = 3.0;
  p.components = 8;
  w.waves = make_wave_field(p);
  w.current.set_to(0.3, 1.0);
  Simulator sim(testing::eboat(), w);
  sim.reset(initial_state(testing::eboat(), {}, 3));
  Actuation a;
  a.sheet_rad = 0.7;
  a.propeller = 1;
  sim.step(a);  // warm-up
  const long before = g_allocations.load();
  for (int i = 0; i < 5000; ++i) {
    a.rudder_rad = (i / 500 % 2 == 0) ? 0.2 : -0.2;
    sim.step(a);
  }
  sim.refresh_data();
  EXPECT_EQ(g_allocations.load() - before, 0);
  // the counter works: an allocation is seen
  const long probe = g_allocations.load();
  int* volatile x = new int(7);  // volatile: the allocation cannot be elided
  EXPECT_EQ(g_allocations.load() - probe, 1);
  delete x;
}

TEST(NoAllocation, SensorSuiteWithTheScannerAndCollisionChecks) {
  const BoatModel& m = testing::eboat();
  Simulator sim(m, testing::wind_world(10.0, 60.0));
  sim.reset(initial_state(m, {}, 3));
  std::vector<Obstacle> obs;
  for (int i = 0; i < 8; ++i) obs.push_back({Circle{0.6}, {10.0 + 6.0 * i, i % 2 ? 5.0 : -5.0, 0.0}, Fixed{}, "buoy"});
  obs.push_back({Box{3.0, 1.0}, {40.0, -30.0, 1.57}, ConstantVelocity{{0.0, 1.0}}, "vessel"});
  obs.push_back({Polygon{{{50, -10}, {50, 10}, {60, 10}, {60, -10}}}, {}, Fixed{}, "island"});
  const ObstacleSet set(obs);
  const CollisionChecker checker;
  SensorSuite suite(m, -22.87, -43.15);
  suite.reset(5);
  const Vec2 wp(100.0, 0.0);
  Actuation a;
  a.sheet_rad = 0.7;
  a.propeller = 1;
  suite.update(m, sim.world(), sim.state(), sim.data(), sim.mutable_state().rng, &wp, &set);  // warm-up
  const long before = g_allocations.load();
  std::uint64_t scans = 0;
  for (int i = 0; i < 3000; ++i) {
    sim.step(a);
    const BoatState& s = sim.state();
    suite.update(m, sim.world(), s, sim.data(), sim.mutable_state().rng, &wp, &set);
    scans += suite.scanned_this_step();
    (void)checker.check(set, Pose2{s.eta[0], s.eta[1], s.eta[5]}, s.time_s);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(scans, 1000u);  // 40 Hz over 30 s
}

}  // namespace
}  // namespace brisa
