#include "validation/runs.h"

#include <gtest/gtest.h>

#include "support/eboat.h"

namespace brisa::validation {
namespace {

// A run that diverges stops early and is counted in the context, so that
// run_suite() fails the experiment (its metrics come from a truncated log).
TEST(RunLogged, CountsTheRunsThatDiverge) {
  int diverged = 0;
  const Context c{&testing::eboat(), BRISA_DATA_DIR "/validation", true, &diverged};
  Simulator sim(testing::eboat(), World{}, 0.01);
  BoatState s = initial_state(testing::eboat(), {}, 0);
  sim.reset(s);
  const auto calm = run_logged(c, sim, 1.0, 0.1, [](const Simulator&, Actuation&) {});
  EXPECT_EQ(calm.size(), 11u);
  EXPECT_EQ(diverged, 0);
  s.nu[3] = 1e6;  // spinning: beyond the divergence limits, flagged at the first step
  sim.reset(s);
  const auto bad = run_logged(c, sim, 1.0, 0.1, [](const Simulator&, Actuation&) {});
  EXPECT_EQ(bad.size(), 2u);  // t = 0 and the last finite state
  EXPECT_EQ(diverged, 1);
}

}  // namespace
}  // namespace brisa::validation
