// Evaluation of a policy on a waypoint task (docs/agents.md): `episodes`
// episodes, episode j reset with seed + j, so the figures depend only on the
// task, the policy and the seed, never on how many envs or threads run them.
// The envs and buffers are allocated once up front; the loop does not
// allocate.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "agents/policy.h"
#include "rl/task.h"

namespace brisa::agents {

/// Where the true wind comes from relative to the waypoint's bearing from
/// the start, |wrap(wind_from - bearing)|: 0 = the waypoint dead upwind.
enum class WindSector { upwind, close, beam, broad, downwind };  ///< [0,45) [45,80) [80,110) [110,150) [150,180] deg
inline constexpr int kWindSectors = 5;

/// The sector of an angle [rad], wrapped to [-pi, pi] and its absolute value
/// taken; within 1e-9 deg under a boundary counts as on it.
WindSector wind_sector(double wind_off_waypoint_rad);
/// "upwind", "close", "beam", "broad", "downwind".
const char* sector_name(WindSector s);

struct EpisodeResult {
  std::uint64_t seed = 0;
  bool success = false;           ///< the waypoint was reached
  bool out_of_range = false;      ///< ended beyond D_max (terminated, not a success)
  bool diverged = false;
  double episode_return = 0.0;
  int length = 0;                 ///< env steps
  int propeller_steps = 0;        ///< steps that ended with |propeller level| > 0
  double final_distance_m = 0.0;
  double wind_speed_mps = 0.0, wind_from_rad = 0.0, heading0_rad = 0.0;
  double wind_off_waypoint_rad = 0.0;  ///< |wrap(wind_from - waypoint bearing from the start)| in [0, pi]
  WindSector sector = WindSector::upwind;
};

struct SectorStats {
  int episodes = 0;
  int successes = 0;
  double success_rate() const { return episodes > 0 ? static_cast<double>(successes) / episodes : 0.0; }
};

struct EvalResult {
  std::string env, policy;
  int episodes = 0;
  std::uint64_t seed = 0;
  double success_rate = 0.0;
  double mean_return = 0.0;
  double mean_length = 0.0;     ///< env steps
  double median_length = 0.0;   ///< env steps (mean of the middle two for an even count)
  double propeller_usage = 0.0; ///< steps with |level| > 0 / all steps, over every episode
  std::array<SectorStats, kWindSectors> sectors{};
  std::vector<EpisodeResult> per_episode;  ///< in episode order
  int num_envs = 0, num_threads = 0;
  double wall_s = 0.0;
};

struct EvalOptions {
  int episodes = 200;
  std::uint64_t seed = 1000000;  ///< episode j: seed + j (far from the training seeds)
  int num_threads = 1;           ///< <= 0: one per hardware thread
  int num_envs = 0;              ///< envs stepped side by side; <= 0: min(episodes, 16 x threads)
};

/// Runs the evaluation. Throws std::invalid_argument for episodes < 1 or a
/// non-finite action from the policy.
EvalResult evaluate(std::shared_ptr<const rl::TaskSpec> task, Policy& policy, const EvalOptions& options = {});
inline EvalResult evaluate(std::shared_ptr<const rl::TaskSpec> task, Policy& policy, int episodes,
                           std::uint64_t seed, int num_threads = 1) {
  return evaluate(std::move(task), policy, EvalOptions{episodes, seed, num_threads, 0});
}

}  // namespace brisa::agents
