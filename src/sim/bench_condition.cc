#include "sim/bench_condition.h"

#include "core/units.h"

namespace brisa {

BenchCondition make_bench_condition(const BoatModel& m, int wave_components, int warmup_steps) {
  BenchCondition c;
  c.world.wind.set_from(kn2mps(12.0), deg2rad(270.0));
  if (wave_components > 0) {
    WaveSpectrumParams p;
    p.spectrum = WaveSpectrum::jonswap;
    p.significant_height_m = 0.3;
    p.peak_period_s = 3.0;
    p.from_deg = 270.0;
    p.components = wave_components;
    p.spread_deg = 30.0;
    p.steepness = 0.5;
    p.seed = 1;
    c.world.waves = make_wave_field(p, m.gravity);
  }
  c.command.rudder_rad = deg2rad(2.0);
  c.command.sheet_rad = deg2rad(45.0);
  c.command.propeller = 0;
  StartPose pose;
  pose.surge_mps = 1.5;
  Simulator sim(m, c.world, c.dt_s);
  sim.reset(initial_state(m, pose, 1));
  for (int i = 0; i < warmup_steps; ++i) sim.step(c.command);
  c.state = sim.state();
  return c;
}

}  // namespace brisa
