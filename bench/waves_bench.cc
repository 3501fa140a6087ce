// Sea-surface evaluation cost (docs/waves.md, "Speed").
//   brisa_bench --benchmark_filter='Waves|Sincos'
// Arguments: /components/inversion_iterations. Query points and time change
// every call (realistic inputs, nothing folds away).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "core/fast_trig.h"
#include "sim/fields/waves.h"

namespace brisa {
namespace {

WaveField bench_field(const benchmark::State& state) {
  WaveSpectrumParams p;
  p.significant_height_m = 0.5;
  p.peak_period_s = 3.0;
  p.from_deg = 200.0;
  p.components = static_cast<int>(state.range(0));
  p.seed = 1;
  WaveField w = make_wave_field(p);
  w.inversion_iterations = static_cast<int>(state.range(1));
  return w;
}

// Hull-like points that change every call (no constant folding, realistic inputs).
struct Probe {
  std::array<double, 8> north{0.3, -0.4, 0.6, -0.7, 0.2, -0.1, 0.5, -0.6};
  std::array<double, 8> east{0.2, 0.2, -0.2, -0.2, 0.1, -0.1, 0.0, 0.3};
  int i = 0;
  double t = 100.0;
  void next() {
    i = (i + 1) & 7;
    t += 0.0025;
  }
};

void BM_WavesElevation(benchmark::State& state) {
  const WaveField w = bench_field(state);
  Probe p;
  for (auto _ : state) {
    benchmark::DoNotOptimize(elevation(w, p.north[p.i], p.east[p.i], p.t));
    p.next();
  }
}
BENCHMARK(BM_WavesElevation)->Args({8, 3})->Args({8, 0})->Args({16, 3})->Args({32, 3})->Args({64, 3});

void BM_WavesSurfaceJet(benchmark::State& state) {
  const WaveField w = bench_field(state);
  Probe p;
  for (auto _ : state) {
    benchmark::DoNotOptimize(surface_jet(w, p.north[p.i], p.east[p.i], p.t));
    p.next();
  }
}
BENCHMARK(BM_WavesSurfaceJet)->Args({8, 3})->Args({8, 0})->Args({16, 3})->Args({32, 3})->Args({64, 3});

void BM_WavesOrbitalVelocity(benchmark::State& state) {
  const WaveField w = bench_field(state);
  Probe p;
  for (auto _ : state) {
    benchmark::DoNotOptimize(orbital_velocity(w, p.north[p.i], p.east[p.i], 0.4, p.t));
    p.next();
  }
}
BENCHMARK(BM_WavesOrbitalVelocity)->Args({8, 3})->Args({8, 0})->Args({32, 3});

void BM_WavesOrbitalVelocityAt(benchmark::State& state) {
  const WaveField w = bench_field(state);
  Probe p;
  for (auto _ : state) {
    benchmark::DoNotOptimize(orbital_velocity_at(w, p.north[p.i], p.east[p.i], 0.4, p.t));
    p.next();
  }
}
BENCHMARK(BM_WavesOrbitalVelocityAt)->Args({8, 3});

// The jets of 5 points at one time (4 hull strips + the origin): 5 calls vs one batch.
void BM_WavesFiveJetsSingle(benchmark::State& state) {
  const WaveField w = bench_field(state);
  Probe p;
  for (auto _ : state) {
    for (int k = 0; k < 5; ++k) benchmark::DoNotOptimize(surface_jet(w, p.north[k], p.east[k], p.t));
    p.next();
  }
}
BENCHMARK(BM_WavesFiveJetsSingle)->Args({8, 3});

void BM_WavesFiveJetsBatch(benchmark::State& state) {
  const WaveField w = bench_field(state);
  Probe p;
  std::array<Vec2, 5> points;
  for (int k = 0; k < 5; ++k) points[k] = Vec2(p.north[k], p.east[k]);
  std::array<SurfaceJet, 5> jets;
  for (auto _ : state) {
    surface_jets(w, points, p.t, jets);
    benchmark::DoNotOptimize(jets.data());
    benchmark::ClobberMemory();
    p.next();
  }
}
BENCHMARK(BM_WavesFiveJetsBatch)->Args({8, 3});

// The wave work of one physics step as src/sim/physics/dynamics.cc first did
// it (prepare_step_cache: 5 jets, 2 x (elevation + orbital velocity)), and
// with the batch/combined calls.
void BM_WavesStepCacheToday(benchmark::State& state) {
  const WaveField w = bench_field(state);
  Probe p;
  for (auto _ : state) {
    for (int k = 0; k < 5; ++k) benchmark::DoNotOptimize(surface_jet(w, p.north[k], p.east[k], p.t));
    for (int f = 5; f < 7; ++f) {
      const double zeta = elevation(w, p.north[f], p.east[f], p.t);
      benchmark::DoNotOptimize(orbital_velocity(w, p.north[f], p.east[f], 0.4 + zeta, p.t));
    }
    p.next();
  }
}
BENCHMARK(BM_WavesStepCacheToday)->Args({8, 3});

void BM_WavesStepCacheBatched(benchmark::State& state) {
  const WaveField w = bench_field(state);
  Probe p;
  std::array<Vec2, 5> points;
  for (int k = 0; k < 5; ++k) points[k] = Vec2(p.north[k], p.east[k]);
  std::array<SurfaceJet, 5> jets;
  for (auto _ : state) {
    surface_jets(w, points, p.t, jets);
    benchmark::DoNotOptimize(jets.data());
    for (int f = 5; f < 7; ++f) benchmark::DoNotOptimize(orbital_velocity_at(w, p.north[f], p.east[f], 0.4, p.t));
    benchmark::ClobberMemory();
    p.next();
  }
}
BENCHMARK(BM_WavesStepCacheBatched)->Args({8, 3});

// The wave work of one physics step as src/sim/physics/dynamics.cc does it
// now (sea_at_boat): the 4 hull strips tracked from step to step (Newton,
// warm start; the points move 0.03 m and the time 0.01 s per call) and the
// 2 foils' linear orbital velocities and their rates.
void BM_WavesStepCacheTracked(benchmark::State& state) {
  const WaveField w = bench_field(state);
  Probe p;
  std::array<PointBlock, 1> strips{PointBlock{Double4{p.north[0], p.north[1], p.north[2], p.north[3]},
                                              Double4{p.east[0], p.east[1], p.east[2], p.east[3]}}};
  const std::array<Vec3, 2> foils{Vec3(p.north[5], p.east[5], 0.3), Vec3(p.north[6], p.east[6], 0.6)};
  const std::array<Vec3, 2> motion{Vec3(3.0, 0.0, 0.0), Vec3(3.0, 0.0, 0.0)};
  std::array<SurfaceJetBlock, 1> jets;
  std::array<Vec3, 2> velocity, rate;
  SurfaceTrack track;
  double t = p.t;
  for (auto _ : state) {
    sea_at_boat(w, t, strips, track, jets, foils, motion, velocity, rate);
    benchmark::DoNotOptimize(jets.data());
    benchmark::DoNotOptimize(velocity.data());
    benchmark::DoNotOptimize(rate.data());
    benchmark::ClobberMemory();
    strips[0].north += 0.03;
    t += 0.01;
  }
  state.counters["passes"] = track.passes;
}
BENCHMARK(BM_WavesStepCacheTracked)->Args({8, 3});

// Sine and cosine of 64 phases, fast vs libm.
void BM_FastSincos64(benchmark::State& state) {
  alignas(32) std::array<double, 64> x{}, s{}, c{};
  for (int i = 0; i < 64; ++i) x[i] = 0.37 * i - 11.0;
  for (auto _ : state) {
    for (int i = 0; i < 64; ++i) {
      const SinCos sc = fast_sincos(x[i]);
      s[i] = sc.sin;
      c[i] = sc.cos;
    }
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
    x[0] += 1e-9;
  }
}
BENCHMARK(BM_FastSincos64);

void BM_StdSincos64(benchmark::State& state) {
  alignas(32) std::array<double, 64> x{}, s{}, c{};
  for (int i = 0; i < 64; ++i) x[i] = 0.37 * i - 11.0;
  for (auto _ : state) {
    for (int i = 0; i < 64; ++i) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
    benchmark::DoNotOptimize(s.data());
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
    x[0] += 1e-9;
  }
}
BENCHMARK(BM_StdSincos64);

}  // namespace
}  // namespace brisa
