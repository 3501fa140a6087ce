// A persistent pool of worker threads for one parallel-for at a time: item
// range [0, n) cut into one contiguous block per thread, the calling thread
// taking block 0. Blocks are fixed by (n, threads), never stolen, so a
// caller whose items are independent gets the same results for any count.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace brisa::rl {

class ThreadPool {
 public:
  /// threads >= 1 (1: everything runs on the calling thread).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// fn(begin, end) over blocks of [0, n); returns when all are done and
  /// rethrows the first exception of any block.
  void parallel_for(int n, const std::function<void(int, int)>& fn);

 private:
  void worker_loop(int index);
  void run_block(int block, int n, const std::function<void(int, int)>& fn);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int n_ = 0;
  std::uint64_t generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace brisa::rl
