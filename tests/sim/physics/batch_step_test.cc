// step_batch() against step(): four different boats in the lanes follow
// step()'s trajectories to rounding (calm, waves, a moving rudder and sheet,
// current, the propeller), a lane's bits do not depend on the other lanes,
// and a diverged boat is flagged and kept at its last finite state.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/units.h"
#include "sim/bench_condition.h"
#include "sim/physics/batch_step.h"
#include "sim/physics/step.h"
#include "support/eboat.h"

namespace brisa {
namespace {

using testing::eboat;

struct Boat {
  World world;
  BoatState state;
  Actuation command;
  SurfaceTrack track;
};

// Four boats in different conditions: beam reach in calm water (its wind
// changing within each step, as a Weather moves it), beam reach
// in 8 waves, rudder and sheet moving under power in a current, running
// with the sheet eased (the boom against its stop).
std::array<Boat, 4> four_boats() {
  const BenchCondition calm = make_bench_condition(eboat(), 0, 500);
  const BenchCondition waves = make_bench_condition(eboat(), 8, 500);
  std::array<Boat, 4> b;
  b[0] = Boat{calm.world, calm.state, calm.command, {}};
  b[0].world.wind.rate_n = Vec3(0.2, -0.1, 0.0);  // a weather's wind moving over the step
  b[1] = Boat{waves.world, waves.state, waves.command, {}};
  b[2] = Boat{calm.world, initial_state(eboat(), {3.0, -2.0, 0.5, 1.0}, 7), {}, {}};
  b[2].world.current.velocity_n = Vec3(0.3, -0.2, 0.0);
  b[2].command = Actuation{deg2rad(-25.0), deg2rad(70.0), 4};
  b[3] = Boat{calm.world, calm.state, calm.command, {}};
  b[3].state.eta[5] = deg2rad(80.0);  // wind from astern-ish
  b[3].command.sheet_rad = deg2rad(90.0);
  return b;
}

void step_all(std::array<Boat, 4>& b, double dt, int n_lanes) {
  std::array<BatchBoat, 4> lanes;
  for (int j = 0; j < 4; ++j) lanes[j] = BatchBoat{&b[j].world, &b[j].command, &b[j].state, &b[j].track};
  for (int j = 0; j < 4; j += n_lanes)
    step_batch(eboat(), dt, std::span<const BatchBoat>(lanes.data() + j, static_cast<std::size_t>(n_lanes)));
}

double state_difference(const BoatState& a, const BoatState& b) {
  return std::max({(a.eta - b.eta).cwiseAbs().maxCoeff(), (a.nu - b.nu).cwiseAbs().maxCoeff(),
                   std::abs(a.boom_rad - b.boom_rad), std::abs(a.boom_rate_radps - b.boom_rate_radps)});
}

TEST(BatchStep, FollowsStepToRounding) {
  std::array<Boat, 4> batch = four_boats(), single = four_boats();
  StepData d;
  const int n = 1000;  // 10 s
  for (int k = 0; k < n; ++k) {
    step_all(batch, 0.01, 4);
    for (Boat& b : single) step(eboat(), b.world, b.command, 0.01, b.state, d, &b.track);
    // the commands change during the run
    if (k == 300) {
      for (auto* set : {&batch, &single}) {
        (*set)[0].command.rudder_rad = deg2rad(10.0);
        (*set)[2].command.sheet_rad = deg2rad(20.0);
        (*set)[3].command.propeller = -3;
      }
    }
  }
  for (int j = 0; j < 4; ++j) {
    const double diff = state_difference(batch[j].state, single[j].state);
    std::printf("boat %d: largest state difference after 10 s %.2e\n", j, diff);
    EXPECT_FALSE(batch[j].state.diverged);
    EXPECT_LT(diff, 1e-9) << "boat " << j;
    EXPECT_EQ(batch[j].state.time_s, single[j].state.time_s);
    EXPECT_EQ(batch[j].state.rudder_rad, single[j].state.rudder_rad);
    EXPECT_EQ(batch[j].state.sheet_limit_rad, single[j].state.sheet_limit_rad);
    EXPECT_EQ(batch[j].state.propeller_level, single[j].state.propeller_level);
  }
  // the boats moved apart (the comparison is not of four copies of one run)
  EXPECT_GT((batch[0].state.eta - batch[2].state.eta).head<2>().norm(), 1.0);
  EXPECT_GT(std::abs(batch[3].state.boom_rad), deg2rad(60.0));
}

TEST(BatchStep, ALaneDoesNotDependOnTheOtherLanes) {
  std::array<Boat, 4> four = four_boats(), alone = four_boats();
  for (int k = 0; k < 300; ++k) {
    step_all(four, 0.01, 4);
    step_all(alone, 0.01, 1);
  }
  // boat 1 in lane 1 next to three others, and in lane 0 by itself
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(four[j].state.eta, alone[j].state.eta) << "boat " << j;
    EXPECT_EQ(four[j].state.nu, alone[j].state.nu) << "boat " << j;
    EXPECT_EQ(four[j].state.boom_rad, alone[j].state.boom_rad) << "boat " << j;
  }
}

TEST(BatchStep, MoreBoatsThanLanesAreSteppedInBatches) {
  std::array<Boat, 4> a = four_boats(), b = four_boats();
  Boat fifth{a[1].world, a[1].state, a[1].command, {}};
  Boat fifth_ref = fifth;
  std::array<BatchBoat, 5> five;
  for (int j = 0; j < 4; ++j) five[j] = BatchBoat{&a[j].world, &a[j].command, &a[j].state, &a[j].track};
  five[4] = BatchBoat{&fifth.world, &fifth.command, &fifth.state, &fifth.track};
  const BatchBoat alone{&fifth_ref.world, &fifth_ref.command, &fifth_ref.state, &fifth_ref.track};
  for (int k = 0; k < 50; ++k) {
    step_batch(eboat(), 0.01, five);
    step_all(b, 0.01, 4);
    step_batch(eboat(), 0.01, std::span<const BatchBoat>(&alone, 1));
  }
  for (int j = 0; j < 4; ++j) EXPECT_EQ(a[j].state.eta, b[j].state.eta) << "boat " << j;
  EXPECT_EQ(fifth.state.eta, fifth_ref.state.eta);
  EXPECT_GT(fifth.state.time_s, 0.49);
}

TEST(BatchStep, ADivergedBoatIsFlaggedAndTheOthersGoOn) {
  std::array<Boat, 4> b = four_boats(), ref = four_boats();
  b[2].state.nu[0] = std::numeric_limits<double>::quiet_NaN();  // a bad state handed in
  step_all(b, 0.01, 4);
  step_all(ref, 0.01, 4);
  EXPECT_TRUE(b[2].state.diverged);
  EXPECT_TRUE(std::isnan(b[2].state.nu[0]));  // not evaluated: left as handed in
  for (int j : {0, 1, 3}) {
    EXPECT_FALSE(b[j].state.diverged);
    EXPECT_EQ(b[j].state.eta, ref[j].state.eta);
  }
  // a boat thrown out of the limits inside the step is restored and flagged
  std::array<Boat, 4> c = four_boats();
  c[0].state.eta[4] = 1.49;  // pitch just under the 1.5 rad limit, pitching up fast
  c[0].state.nu[4] = 20.0;
  const BoatState before = c[0].state;
  step_all(c, 0.01, 4);
  EXPECT_TRUE(c[0].state.diverged);
  EXPECT_EQ(c[0].state.eta, before.eta);
  EXPECT_EQ(c[0].state.nu, before.nu);
  EXPECT_EQ(c[0].state.time_s, before.time_s);
  EXPECT_FALSE(c[1].state.diverged);
}

}  // namespace
}  // namespace brisa
