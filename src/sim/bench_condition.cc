#include "sim/bench_condition.h"

#include <chrono>
#include <stdexcept>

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
  c.state = initial_state(m, pose, 1);
  Simulator sim = bench_simulator(m, c);
  for (int i = 0; i < warmup_steps; ++i) sim.step(c.command);
  c.state = sim.state();
  return c;
}

BenchCondition make_bench_weather_condition(const BoatModel& m, int warmup_steps) {
  BenchCondition c = make_bench_condition(m, 0, 0);
  WeatherSpec w;
  w.wind.model = WindModel::gusty;
  w.wind.speed_mps = kn2mps(12.0);
  w.wind.from_rad = deg2rad(270.0);
  w.sea.from_wind = true;
  w.sea.fetch_m = 10000.0;
  w.sea.shape.components = 8;
  w.sea.shape.spread_deg = 30.0;
  w.sea.shape.steepness = 0.5;
  w.sea.shape.seed = 1;
  c.weather = Weather(w, 1, m.gravity);
  Simulator sim = bench_simulator(m, c);
  for (int i = 0; i < warmup_steps; ++i) sim.step(c.command);
  c.state = sim.state();
  c.world = sim.world();
  c.weather = sim.weather();
  return c;
}

Simulator bench_simulator(const BoatModel& m, const BenchCondition& c) {
  Simulator sim(m, c.world, c.dt_s);
  sim.reset(c.state);
  if (c.weather.active()) sim.set_weather(c.weather);
  return sim;
}

double time_bench_steps(const BoatModel& m, const BenchCondition& c, long steps) {
  Simulator sim = bench_simulator(m, c);
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) sim.step(c.command);
  const auto t1 = std::chrono::steady_clock::now();
  if (sim.state().diverged) throw std::runtime_error("bench: the reference condition diverged");
  return std::chrono::duration<double>(t1 - t0).count();
}

}  // namespace brisa
