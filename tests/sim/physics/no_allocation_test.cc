// The physics step never allocates: a counting global operator new (for
// this test binary) sees no allocation across thousands of steps, with waves.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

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

}  // namespace
}  // namespace brisa
