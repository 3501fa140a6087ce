// The seeded generator (core/rng.h): equality means the same stream ahead.
#include "core/rng.h"

#include <gtest/gtest.h>

namespace brisa {
namespace {

TEST(Rng, ReseededEqualsFresh) {
  Rng used(3);
  used.normal();
  used.normal();  // the spare is spent, its value still held
  used.normal();  // a spare pending
  used.reseed(5);
  const Rng fresh(5);
  EXPECT_TRUE(used == fresh);
  Rng a = used, b = fresh;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(a.normal(), b.normal());
}

TEST(Rng, APendingSpareCounts) {
  Rng a(7), b(7);
  a.normal();  // a holds a spare normal, b does not
  EXPECT_FALSE(a == b);
  b.normal();
  EXPECT_TRUE(a == b);
}

}  // namespace
}  // namespace brisa
