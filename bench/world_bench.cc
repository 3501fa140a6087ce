// World queries (docs/world.md, docs/performance.md "World: collisions and
// ray scanner"):
//   brisa_bench --benchmark_filter='Collision|Scan'
// BM_CollisionCheck/N: one CollisionChecker::check of the E-Boat footprint
// against N buoys (r 0.3-1.5 m) spread over a 300 x 300 m field (static,
// grid broad phase), the boat sailing through the field at 4 m/s (the pose
// moves 0.04 m per call: one physics step). BM_CollisionCheckDense: 500
// buoys in 60 x 60 m (about 2 buoys per hull-sized cell). BM_Scan10: one
// full 121-ray scan with 10 obstacles within 60 m (7 buoys, a box, a moving
// vessel, an 8-vertex concave island), the boat turning slowly.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "core/units.h"
#include "sim/sensors/ray_scanner.h"
#include "sim/world/collision.h"

namespace brisa {
namespace {

ObstacleSet buoy_field(int n, double side_m, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Obstacle> obs;
  for (int i = 0; i < n; ++i)
    obs.push_back({Circle{rng.uniform(0.3, 1.5)}, {rng.uniform(0, side_m), rng.uniform(0, side_m), 0.0}, Fixed{}, ""});
  return ObstacleSet(obs);
}

void run_collisions(benchmark::State& state, const ObstacleSet& set, double side_m) {
  const CollisionChecker checker;
  const double psi = 0.7, dn = 0.04 * std::cos(psi), de = 0.04 * std::sin(psi);  // 4 m/s x 0.01 s
  Pose2 p{0.0, 0.0, psi};
  double t = 0.0;
  long contacts = 0;
  for (auto _ : state) {
    const CollisionResult r = checker.check(set, p, t);
    contacts += r.collided;
    benchmark::DoNotOptimize(r);
    p.north_m += dn;  // through the field and round again
    p.east_m += de;
    if (p.north_m > side_m || p.east_m > side_m) p.north_m = p.east_m * 0.37, p.east_m = 0.0;
    t += 0.01;
  }
  state.counters["contact_fraction"] = benchmark::Counter(static_cast<double>(contacts) / state.iterations());
}

void BM_CollisionCheck(benchmark::State& state) {
  const ObstacleSet set = buoy_field(static_cast<int>(state.range(0)), 300.0, 11);
  run_collisions(state, set, 300.0);
}
BENCHMARK(BM_CollisionCheck)->Arg(0)->Arg(10)->Arg(500)->Arg(5000);

void BM_CollisionCheckDense(benchmark::State& state) {
  const ObstacleSet set = buoy_field(500, 60.0, 12);
  run_collisions(state, set, 60.0);
}
BENCHMARK(BM_CollisionCheckDense);

ObstacleSet ten_obstacles() {
  std::vector<Obstacle> obs;
  const double buoys[7][2] = {{20, -8}, {25, 6}, {32, -2}, {40, 12}, {45, -15}, {52, 3}, {15, 18}};
  for (const auto& b : buoys) obs.push_back({Circle{0.6}, {b[0], b[1], 0.0}, Fixed{}, "buoy"});
  obs.push_back({Box{0.75, 0.75}, {35.0, 0.0, 0.3}, Fixed{}, "box2"});  // spec §9.4
  obs.push_back({Box{3.0, 1.2}, {30.0, 25.0, -kPi / 2}, ConstantVelocity{{0.0, -1.5}}, "vessel"});
  obs.push_back({Polygon{{{48, -30}, {48, -10}, {58, -10}, {58, -16}, {52, -16}, {52, -24}, {58, -24}, {58, -30}}},
                 {}, Fixed{}, "island"});
  return ObstacleSet(obs);
}

void BM_Scan10(benchmark::State& state) {
  const ObstacleSet set = ten_obstacles();
  RayScannerConfig c;
  c.mount_m = Vec3(0.966718, 0.0, -1.179962);
  RayScanner scanner(c);
  Rng rng(13);
  double t = 0.0, psi = -0.3;
  for (auto _ : state) {
    scanner.scan(set, Pose2{0.0, 0.0, psi}, t, rng);
    benchmark::DoNotOptimize(scanner.reading().sectors_m);
    t += 0.025;
    psi = psi > 0.3 ? -0.3 : psi + 0.001;
  }
}
BENCHMARK(BM_Scan10);

void BM_ScanEmpty(benchmark::State& state) {  // the floor: 121 noise draws and the sectors
  const ObstacleSet set;
  RayScanner scanner;
  Rng rng(14);
  for (auto _ : state) {
    scanner.scan(set, Pose2{}, 0.0, rng);
    benchmark::DoNotOptimize(scanner.reading().sectors_m);
  }
}
BENCHMARK(BM_ScanEmpty);

void BM_Scan500Buoys(benchmark::State& state) {
  const ObstacleSet set = buoy_field(500, 300.0, 11);
  RayScanner scanner;
  Rng rng(15);
  Pose2 p{150.0, 150.0, 0.0};
  for (auto _ : state) {
    scanner.scan(set, p, 0.0, rng);
    benchmark::DoNotOptimize(scanner.reading().sectors_m);
    p.heading_rad += 0.01;
  }
}
BENCHMARK(BM_Scan500Buoys);

}  // namespace
}  // namespace brisa
