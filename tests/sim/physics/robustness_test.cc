// Random conditions and commands: the boat stays finite and upright in
// realistic weather; in absurd weather the core flags, never crashes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;

struct Sweep {
  int diverged = 0;
  double max_abs_roll = 0.0;
  bool all_finite = true;
};

Sweep sweep(int cases, double max_kn, double max_hs, double min_tp, std::uint64_t seed) {
  Rng r(seed);
  Sweep out;
  for (int n = 0; n < cases; ++n) {
    World w;
    const double kn = r.uniform(0.0, max_kn), from = r.uniform(0.0, kTwoPi);
    w.wind.set_from(kn2mps(kn), from);
    const double cur = r.uniform(0.0, 1.0), to = r.uniform(0.0, kTwoPi);
    w.current.set_to(cur, to);
    WaveSpectrumParams p;
    p.significant_height_m = r.uniform(0.0, max_hs);
    p.peak_period_s = r.uniform(min_tp, 8.0);
    p.from_deg = r.uniform(0.0, 360.0);
    p.seed = static_cast<std::uint64_t>(n);
    w.waves = make_wave_field(p);
    Simulator sim(eboat(), w);
    const double heading = r.uniform(0.0, kTwoPi), surge = r.uniform(0.0, 3.0);
    sim.reset(initial_state(eboat(), {0.0, 0.0, heading, surge}, static_cast<std::uint64_t>(n)));
    Actuation a;
    for (int i = 0; i < 3000 && !sim.state().diverged; ++i) {
      if (i % 500 == 0) {
        a.rudder_rad = r.uniform(-1.05, 1.05);
        a.sheet_rad = r.uniform(0.0, 1.57);
        a.propeller = static_cast<int>(std::floor(r.uniform(-5.0, 6.0)));
      }
      sim.step(a);
      out.max_abs_roll = std::max(out.max_abs_roll, std::abs(sim.state().eta[3]));
    }
    out.diverged += sim.state().diverged ? 1 : 0;
    out.all_finite = out.all_finite && sim.state().eta.allFinite() && sim.state().nu.allFinite();
  }
  return out;
}

TEST(Robustness, RealisticWeatherStaysFiniteAndUpright) {
  // up to 30 kn, H_s 0.5 m, T_p >= 3 s, random commands every 5 s
  const Sweep s = sweep(60, 30.0, 0.5, 3.0, 42);
  EXPECT_EQ(s.diverged, 0);
  EXPECT_TRUE(s.all_finite);
  EXPECT_LT(rad2deg(s.max_abs_roll), 60.0);
}

TEST(Robustness, AbsurdWeatherIsFlaggedNeverCrashes) {
  // 40 kn and breaking-steep seas for a 2.5 m boat: capsizes and pitch-poles happen,
  // and a pitch beyond the Euler limit is flagged as divergence with a finite state
  const Sweep s = sweep(40, 40.0, 1.5, 2.0, 7);
  EXPECT_TRUE(s.all_finite);
  EXPECT_GT(s.diverged, 0);  // the flag path is exercised
}

}  // namespace
}  // namespace brisa
