// Env-step throughput of a task (what `brisa bench` reports in "env"):
// uniform random actions in [-1, 1] from a fixed-seed RNG, episodes reset
// as they end, wall time over at least min_seconds.
#pragma once

#include <string>

namespace brisa::rl {

struct Throughput {
  double steps_per_s = 0.0;  ///< env steps (each one control period) per wall second
  long long steps = 0;
  double seconds = 0.0;
};

Throughput measure_env(const std::string& task_id, double min_seconds);
Throughput measure_vector_env(const std::string& task_id, int num_envs, int num_threads, double min_seconds);

}  // namespace brisa::rl
