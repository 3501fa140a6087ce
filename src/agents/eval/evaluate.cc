#include "agents/eval/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <span>
#include <string>
#include <thread>

#include "core/units.h"
#include "rl/registry.h"
#include "rl/thread_pool.h"
#include "rl/waypoint_env.h"

namespace brisa::agents {

WindSector wind_sector(double a) {
  // 1e-9 deg up: an angle on a boundary, computed from a bearing and a wind
  // direction (rounding ~1e-14 deg), counts as on it
  const double deg = rad2deg(std::abs(wrap_pi(a))) + 1e-9;
  if (deg < 45.0) return WindSector::upwind;
  if (deg < 80.0) return WindSector::close;
  if (deg < 110.0) return WindSector::beam;
  if (deg < 150.0) return WindSector::broad;
  return WindSector::downwind;
}

const char* sector_name(WindSector s) {
  switch (s) {
    case WindSector::upwind: return "upwind";
    case WindSector::close: return "close";
    case WindSector::beam: return "beam";
    case WindSector::broad: return "broad";
    case WindSector::downwind: return "downwind";
  }
  return "?";
}

namespace {

// One env slot: the episode it runs and that episode's tallies.
struct Slot {
  int episode = -1;  // -1: idle (no episodes left)
  EpisodeResult r;
};

void start_episode(rl::WaypointEnv& env, Slot& slot, int episode, std::uint64_t seed, float* obs) {
  rl::EnvInfo info;
  slot.episode = episode;
  slot.r = EpisodeResult{};
  slot.r.seed = seed + static_cast<std::uint64_t>(episode);
  env.reset(slot.r.seed, rl::ResetOptions{}, obs, info);
  slot.r.wind_speed_mps = info.wind_speed_mps;
  slot.r.wind_from_rad = info.wind_from_rad;
  slot.r.heading0_rad = info.heading0_rad;
  const Vec2 wp = env.waypoint_ne();  // the start is the origin
  slot.r.wind_off_waypoint_rad = std::abs(wrap_pi(info.wind_from_rad - std::atan2(wp.y(), wp.x())));
  slot.r.sector = wind_sector(slot.r.wind_off_waypoint_rad);
}

}  // namespace

EvalResult evaluate(std::shared_ptr<const rl::TaskSpec> task, Policy& policy, const EvalOptions& o) {
  if (!task) throw std::invalid_argument("evaluate: no task");
  if (o.episodes < 1) throw std::invalid_argument("evaluate: episodes must be >= 1");
  const auto t0 = std::chrono::steady_clock::now();
  int threads = o.num_threads > 0 ? o.num_threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int n = std::min(o.episodes, o.num_envs > 0 ? o.num_envs : 16 * threads);
  threads = std::min(threads, n);

  // Everything allocated once, up front.
  const auto model = rl::task_boat(*task);
  std::vector<rl::WaypointEnv> envs;
  envs.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) envs.emplace_back(task, model);
  const std::size_t od = envs.front().observation_space().dim(), ad = envs.front().action_space().dim();
  std::vector<float> obs(od * n, 0.0f), act(ad * n, 0.0f);
  std::vector<Slot> slots(static_cast<std::size_t>(n));
  std::vector<std::uint8_t> ended(static_cast<std::size_t>(n), 0);
  EvalResult res;
  res.per_episode.resize(static_cast<std::size_t>(o.episodes));
  rl::ThreadPool pool(threads);
  // step_group's arguments, one slot per env
  std::vector<rl::WaypointEnv*> group(static_cast<std::size_t>(n));
  std::vector<const float*> acts(static_cast<std::size_t>(n));
  std::vector<float*> outs(static_cast<std::size_t>(n));
  std::vector<int> index(static_cast<std::size_t>(n));
  std::vector<rl::StepResult> results(static_cast<std::size_t>(n));

  int next = 0, active = 0;
  for (int i = 0; i < n; ++i, ++next, ++active) {
    start_episode(envs[i], slots[i], next, o.seed, obs.data() + od * i);
    policy.begin_episode(i);
  }
  while (active > 0) {
    policy.act(obs.data(), n, act.data());
    for (int i = 0; i < n; ++i) {
      if (slots[i].episode < 0) continue;
      for (std::size_t k = 0; k < ad; ++k)
        if (!std::isfinite(act[ad * i + k]))
          throw std::invalid_argument("evaluate: policy '" + policy.name() + "' returned a non-finite action");
    }
    pool.parallel_for(n, [&](int begin, int end) {
      // the running episodes step in groups whose physics is batched (the
      // same bits as one env at a time); a block fills its own range of the
      // buffers, from its start
      std::size_t m = static_cast<std::size_t>(begin);
      for (int i = begin; i < end; ++i) {
        if (slots[i].episode < 0) continue;
        group[m] = &envs[i];
        acts[m] = act.data() + ad * i;
        outs[m] = obs.data() + od * i;
        index[m++] = i;
      }
      const auto first = static_cast<std::size_t>(begin), count = m - first;
      rl::WaypointEnv::step_group(std::span<rl::WaypointEnv* const>(group.data() + first, count), acts.data() + first,
                                  outs.data() + first, results.data() + first);
      for (std::size_t q = first; q < m; ++q) {
        const int i = index[q];
        const rl::StepResult& r = results[q];
        Slot& s = slots[i];
        s.r.length = r.info.episode_length;
        s.r.episode_return = r.info.episode_return;
        s.r.final_distance_m = r.info.distance_m;
        if (envs[i].simulator().state().propeller_level != 0) ++s.r.propeller_steps;
        ended[i] = r.terminated || r.truncated;
        if (ended[i]) {
          s.r.success = r.info.is_success;
          s.r.diverged = r.info.physics_diverged;
          s.r.out_of_range = r.terminated && !r.info.is_success && !r.info.physics_diverged && !r.info.collided &&
                             r.info.distance_m > envs[i].max_distance_m();
        }
      }
    });
    for (int i = 0; i < n; ++i) {
      if (slots[i].episode < 0 || !ended[i]) continue;
      res.per_episode[static_cast<std::size_t>(slots[i].episode)] = slots[i].r;
      ended[i] = 0;
      if (next < o.episodes) {
        start_episode(envs[i], slots[i], next++, o.seed, obs.data() + od * i);
        policy.begin_episode(i);
      } else {
        slots[i].episode = -1;
        --active;
      }
    }
  }

  res.env = task->id;
  res.policy = policy.name();
  res.episodes = o.episodes;
  res.seed = o.seed;
  res.num_envs = n;
  res.num_threads = threads;
  long steps = 0, propeller_steps = 0, successes = 0;
  double ret = 0.0;
  std::vector<int> lengths;
  lengths.reserve(res.per_episode.size());
  for (const EpisodeResult& e : res.per_episode) {
    steps += e.length;
    propeller_steps += e.propeller_steps;
    successes += e.success;
    ret += e.episode_return;
    lengths.push_back(e.length);
    SectorStats& s = res.sectors[static_cast<std::size_t>(e.sector)];
    ++s.episodes;
    s.successes += e.success;
  }
  const double m = o.episodes;
  res.success_rate = successes / m;
  res.mean_return = ret / m;
  res.mean_length = steps / m;
  std::sort(lengths.begin(), lengths.end());
  const std::size_t h = lengths.size() / 2;
  res.median_length = lengths.size() % 2 ? lengths[h] : 0.5 * (lengths[h - 1] + lengths[h]);
  res.propeller_usage = steps > 0 ? static_cast<double>(propeller_steps) / steps : 0.0;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace brisa::agents
