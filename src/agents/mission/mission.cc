#include "agents/mission/mission.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/rng.h"
#include "core/units.h"
#include "rl/action.h"
#include "rl/observation.h"
#include "rl/reward.h"
#include "sim/io/number_text.h"
#include "sim/scenario_runner.h"
#include "sim/simulator.h"

namespace brisa::agents {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr std::uint64_t kNoiseStream = 7;  // as WaypointEnv

double wind_from_rad(const World& w) {
  const Vec3& v = w.wind.velocity_ref_n;  // velocity the air moves with; it comes from the opposite side
  return std::atan2(-v.y(), -v.x());
}

}  // namespace

std::vector<Diagnostic> mission_problems(const Scenario& sc, const rl::TaskSpec& task) {
  std::vector<Diagnostic> out;
  const int substeps = static_cast<int>(std::lround(task.control_period_s / sc.dt_s));
  if (substeps < 1 || std::abs(substeps * sc.dt_s - task.control_period_s) > 1e-9)
    out.push_back({sc.file, 0, "dt_s", format_number(sc.dt_s),
                   "must divide the control period of " + task.id + " (" + format_number(task.control_period_s) +
                       " s) a whole number of times, for brisa mission"});
  if (sc.waypoints.points.empty())
    out.push_back({sc.file, 0, "waypoints.points", "", "brisa mission needs at least one waypoint"});
  return out;
}

MissionResult run_mission(const Scenario& sc, const BoatModel& m, const rl::TaskSpec& task, Policy& policy,
                          const MissionOptions& o) {
  if (const auto p = mission_problems(sc, task); !p.empty()) throw std::invalid_argument("mission: " + p.front().to_string());
  const int substeps = static_cast<int>(std::lround(task.control_period_s / sc.dt_s));
  Simulator sim(m, make_world(sc, m.gravity), sc.dt_s);
  BoatState start = initial_state(m, sc.start, derive_seed(sc.seed, kNoiseStream));
  sim.reset(start);
  sim.set_weather(Weather(weather_spec(sc), derive_seed(sc.seed, kWeatherSeedStream), m.gravity));
  // Observations are scaled as in training: distance over the task's D_max.
  const double d_max = rl::max_distance(task.reward, task.waypoint_distance_m);
  const double tol = sc.waypoints.tolerance_m;

  MissionResult r;
  r.waypoints = static_cast<int>(sc.waypoints.points.size());
  std::vector<float> obs(task.observations.size()), act(task.actions.size());
  std::array<double, kPointsOfSail> surge_sum{};
  Actuation command;
  int wp = 0;
  double leg_start = 0.0;
  std::int64_t k = 0;
  const auto waypoint = [&](int i) {
    const auto& p = sc.waypoints.points[static_cast<std::size_t>(i)];
    return Vec2(p.first, p.second);
  };
  WeatherEvents events(sc.events, sc.dt_s);  // as brisa sim applies them
  policy.begin_episode(0);
  r.stop_reason = "completed";
  while (wp < r.waypoints) {
    const BoatState& s = sim.state();
    const double t = static_cast<double>(k) * sc.dt_s;
    if (t - leg_start >= o.leg_budget_s) {
      r.stop_reason = "leg budget";
      break;
    }
    const rl::NavValues nav = rl::nav_values(m, sim.world(), s, waypoint(wp));
    rl::write_observation(task.observations, nav, s, d_max, obs.data());
    policy.act(obs.data(), 1, act.data());
    for (float a : act)
      if (!std::isfinite(a)) throw std::runtime_error("mission: policy '" + policy.name() + "' returned a non-finite action");
    command = rl::map_action(task.actions, task.propeller_mapping, m, act.data(), command);

    MissionSample row;
    row.t_s = t;
    row.north_m = s.eta[0], row.east_m = s.eta[1], row.heading_deg = wrap_pi(s.eta[5]) * kDeg;
    row.surge_mps = s.nu[0];
    row.rudder_deg = s.rudder_rad * kDeg, row.sheet_deg = s.sheet_limit_rad * kDeg;  // the actual angles
    row.boom_deg = s.boom_rad * kDeg;
    row.propeller = command.propeller;
    const double twa = wrap_pi(wind_from_rad(sim.world()) - s.eta[5]);
    row.twa_deg = twa * kDeg, row.awa_deg = nav.awa_rad * kDeg, row.aws_mps = nav.aws_mps;
    row.distance_m = nav.distance_m, row.waypoint = wp;
    row.point = point_of_sail(twa);
    r.samples.push_back(row);

    const int pos = static_cast<int>(row.point);
    for (int j = 0; j < substeps && wp < r.waypoints; ++j) {
      events.apply_due(k, sim.position(), sim.mutable_weather(), sim.mutable_world());
      const Vec2 before(sim.state().eta[0], sim.state().eta[1]);
      sim.step(command);
      ++k;
      const BoatState& n = sim.state();
      if (n.diverged) break;
      r.distance_m += (Vec2(n.eta[0], n.eta[1]) - before).norm();
      r.propeller_energy_j += std::abs(sim.data().tau.propeller[0] * n.nu[0]) * sc.dt_s;
      if (n.propeller_level != 0) r.propeller_on_s += sc.dt_s;
      r.time_s[static_cast<std::size_t>(pos)] += sc.dt_s;
      surge_sum[static_cast<std::size_t>(pos)] += n.nu[0] * sc.dt_s;
      if ((Vec2(n.eta[0], n.eta[1]) - waypoint(wp)).norm() < tol) {
        const double now = static_cast<double>(k) * sc.dt_s;
        r.leg_times_s.push_back(now - leg_start);
        leg_start = now;
        ++wp;
        r.total_time_s = now;
        policy.begin_episode(0);  // a new leg: the PID forgets its tack
        break;  // the next decision targets the next waypoint
      }
    }
    if (sim.state().diverged) {
      r.diverged = true;
      r.stop_reason = "diverged";
      break;
    }
  }
  r.waypoints_reached = wp;
  if (wp < r.waypoints) r.total_time_s = static_cast<double>(k) * sc.dt_s;
  for (int i = 0; i < kPointsOfSail; ++i)
    r.mean_surge_mps[static_cast<std::size_t>(i)] =
        r.time_s[static_cast<std::size_t>(i)] > 0 ? surge_sum[static_cast<std::size_t>(i)] / r.time_s[static_cast<std::size_t>(i)] : 0.0;
  return r;
}

}  // namespace brisa::agents
