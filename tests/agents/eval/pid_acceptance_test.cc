// The requirement (docs/agents.md): with the propeller disabled
// (Eboat62-v0), the sailing PID reaches >= 90 % of the waypoints over the
// 200 episodes of `brisa eval --policy pid` (default seed), upwind ones
// included (by tacking / gybing). Eboat63-v0 (propeller) is checked too.
#include <gtest/gtest.h>

#include <cstdio>

#include "agents/eval/evaluate.h"
#include "agents/pid/pid_policy.h"
#include "rl/registry.h"

namespace brisa::agents {
namespace {

EvalResult run_pid(const char* id) {
  const auto task = rl::load_task_spec(id);
  PidPolicy pid(*task);
  const EvalResult r = evaluate(task, pid, EvalOptions{200, 1000000, 2, 0});
  std::printf("%s: success %.3f (upwind %d/%d, close %d/%d, beam %d/%d, broad %d/%d, downwind %d/%d), "
              "mean length %.1f, propeller usage %.3f, %.1f s\n",
              id, r.success_rate, r.sectors[0].successes, r.sectors[0].episodes, r.sectors[1].successes,
              r.sectors[1].episodes, r.sectors[2].successes, r.sectors[2].episodes, r.sectors[3].successes,
              r.sectors[3].episodes, r.sectors[4].successes, r.sectors[4].episodes, r.mean_length,
              r.propeller_usage, r.wall_s);
  return r;
}

TEST(PidAcceptance, ReachesNinetyPercentOfEboat62WaypointsUnderSailAlone) {
  const EvalResult r = run_pid("Eboat62-v0");
  EXPECT_GE(r.success_rate, 0.90);
  EXPECT_EQ(r.propeller_usage, 0.0);
  const SectorStats& up = r.sectors[static_cast<int>(WindSector::upwind)];
  ::testing::Test::RecordProperty("upwind_success", std::to_string(up.success_rate()));
  EXPECT_GT(up.episodes, 20);
  EXPECT_GE(up.success_rate(), 0.75);  // beating works (measured 42/47 = 0.89)
  for (int s = 1; s < kWindSectors; ++s) EXPECT_GE(r.sectors[s].success_rate(), 0.85) << sector_name(static_cast<WindSector>(s));
}

TEST(PidAcceptance, WithAPropellerReachesAlmostEveryWaypointMotoringLittle) {
  const EvalResult r = run_pid("Eboat63-v0");
  EXPECT_GE(r.success_rate, 0.95);
  EXPECT_LT(r.propeller_usage, 0.15);
}

}  // namespace
}  // namespace brisa::agents
