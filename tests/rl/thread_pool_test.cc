#include "rl/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace brisa::rl {
namespace {

TEST(ThreadPool, EveryIndexRunsExactlyOnce) {
  for (int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    for (int n : {0, 1, 5, 16, 17}) {
      std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
      pool.parallel_for(n, [&](int b, int e) {
        for (int i = b; i < e; ++i) hits[static_cast<std::size_t>(i)]++;
      });
      for (int i = 0; i < n; ++i) EXPECT_EQ(hits[static_cast<std::size_t>(i)].load(), 1) << threads << " " << n;
    }
  }
}

TEST(ThreadPool, BlocksAreContiguousAndFixed) {
  ThreadPool pool(3);
  std::vector<int> begins(3, -1);
  pool.parallel_for(10, [&](int b, int) { begins[static_cast<std::size_t>(b == 0 ? 0 : b == 3 ? 1 : 2)] = b; });
  EXPECT_EQ(begins, (std::vector<int>{0, 3, 6}));  // [0,3) [3,6) [6,10)
}

TEST(ThreadPool, AnExceptionOfAnyBlockReachesTheCaller) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.parallel_for(4, [](int b, int) {
    if (b >= 2) throw std::runtime_error("block 2");
  }), std::runtime_error);
  int sum = 0;  // the pool still works afterwards
  pool.parallel_for(1, [&](int b, int e) { sum += e - b; });
  EXPECT_EQ(sum, 1);
}

}  // namespace
}  // namespace brisa::rl
