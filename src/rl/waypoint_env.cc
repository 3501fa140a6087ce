#include "rl/waypoint_env.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <array>

#include "core/rotation.h"
#include "core/units.h"
#include "rl/action.h"
#include "rl/observation.h"
#include "rl/reward.h"
#include "sim/fields/waves.h"
#include "sim/physics/batch_step.h"

namespace brisa::rl {

namespace {

// derive_seed() stream of the boat's sensor-noise RNG within an episode.
constexpr std::uint64_t kBoatNoiseStream = 7;
// derive_seed() streams of the episode's weather (gusts) and wave phases.
constexpr std::uint64_t kWeatherStream = 13, kWaveStream = 1;

}  // namespace

WaypointEnv::WaypointEnv(std::shared_ptr<const TaskSpec> task, std::shared_ptr<const BoatModel> model)
    : task_(std::move(task)),
      model_(std::move(model)),
      obs_space_(task_->observations.size(), -1.0f, 1.0f),
      act_space_(task_->actions.size(), -1.0f, 1.0f),
      sim_(*model_, World{}, task_->physics_dt_s) {
  if (!(task_->physics_dt_s > 0.0) || !(task_->control_period_s > 0.0))
    throw std::invalid_argument("task " + task_->id + ": physics_dt_s and control_period_s must be > 0");
  substeps_ = static_cast<int>(std::lround(task_->control_period_s / task_->physics_dt_s));
  if (substeps_ < 1 || std::abs(substeps_ * task_->physics_dt_s - task_->control_period_s) > 1e-9)
    throw std::invalid_argument("task " + task_->id + ": control_period_s must be a multiple of physics_dt_s");
  rest_state_ = initial_state(*model_, StartPose{}, 0);
  scanner_ = RayScanner(ray_scanner_config(model_->params.sensors));  // the rate is unused: one scan per env step
  for (const ObsTerm& o : task_->observations)
    scans_ = scans_ || (o.kind >= ObsKind::sector_port_outer && o.kind <= ObsKind::sector_starboard_outer);
  World& w = sim_.mutable_world();
  w.wind.shear_exponent = task_->wind_shear_exponent;
}

double WaypointEnv::draw(const Sampler& s) {
  switch (s.kind) {
    case Sampler::Kind::constant: return s.value;
    case Sampler::Kind::uniform: return rng_.uniform(s.lo, s.hi);
    case Sampler::Kind::choice: return s.values[rng_.next_u64() % s.values.size()];
  }
  return s.value;
}

std::string reset_options_problem(const ResetOptions& o) {
  const auto bad = [](const char* key, const std::optional<double>& v, bool positive, bool nonnegative) {
    if (!v) return std::string();
    const double x = *v;
    const bool ok = std::isfinite(x) && (!positive || x > 0.0) && (!nonnegative || x >= 0.0);
    if (ok) return std::string();
    return std::string("reset options: ") + key + " = " + std::to_string(x) + ": must be finite" +
           (positive ? " and > 0" : nonnegative ? " and >= 0" : "");
  };
  for (const std::string& p :
       {bad("wind_speed_mps", o.wind_speed_mps, false, true), bad("wind_from_rad", o.wind_from_rad, false, false),
        bad("heading_rad", o.heading_rad, false, false), bad("waypoint_distance_m", o.waypoint_distance_m, true, false),
        bad("waypoint_bearing_rad", o.waypoint_bearing_rad, false, false),
        bad("obstacle_ahead_m", o.obstacle_ahead_m, false, false),
        bad("obstacle_lateral_m", o.obstacle_lateral_m, false, false)})
    if (!p.empty()) return p;
  return "";
}

void WaypointEnv::reset(std::optional<std::uint64_t> seed, const ResetOptions& o, float* obs,
                        EnvInfo& info) {
  running_ = false;  // until the reset is complete: a refused reset ends the episode
  if (const std::string p = reset_options_problem(o); !p.empty()) throw std::invalid_argument(p);
  if (seed) {
    rng_.reseed(*seed);
    seeded_ = true;
  } else if (!seeded_) {
    std::random_device entropy;
    rng_.reseed((static_cast<std::uint64_t>(entropy()) << 32) ^ entropy());
    seeded_ = true;
  }
  // Draws in a fixed order, each one made even when overridden, so that an
  // option never shifts the later draws of the stream.
  const TaskSpec& t = *task_;
  const double speed = draw(t.wind_speed_mps);
  const double from = draw(t.wind_from_rad);
  const double heading = draw(t.heading_rad);
  double ahead = 0.0, lateral = 0.0, empty = 1.0;  // tasks without an obstacle draw nothing here
  if (t.obstacle.enabled) ahead = draw(t.obstacle.ahead_m), lateral = draw(t.obstacle.lateral_m), empty = rng_.uniform();
  const std::uint64_t noise_seed = derive_seed(rng_.next_u64(), kBoatNoiseStream);
  conditions_ = EnvInfo{};
  conditions_.wind_speed_mps = o.wind_speed_mps.value_or(speed);
  conditions_.wind_from_rad = wrap_pi(o.wind_from_rad.value_or(from));
  conditions_.heading0_rad = wrap_pi(o.heading_rad.value_or(heading));

  BoatState s = rest_state_;
  s.eta[5] = conditions_.heading0_rad;
  s.rng.reseed(noise_seed);
  sim_.reset(s);
  start_weather(noise_seed);
  command_ = Actuation{};

  const double d0 = o.waypoint_distance_m.value_or(t.waypoint_distance_m);
  const double bearing = o.waypoint_bearing_rad.value_or(t.waypoint_bearing_rad);
  waypoint_ = Vec2(d0 * std::cos(bearing), d0 * std::sin(bearing));
  // the box: there when an option places it (the other coordinate drawn) or the draw keeps it
  ResetOptions place = o;
  const bool placed = o.obstacle_ahead_m || o.obstacle_lateral_m;
  if (t.obstacle.enabled && (placed || empty >= t.obstacle.empty_probability)) {
    place.obstacle_ahead_m = o.obstacle_ahead_m.value_or(ahead);
    place.obstacle_lateral_m = o.obstacle_lateral_m.value_or(lateral);
  }
  place_obstacle(place, bearing);
  d_max_ = max_distance(t.reward, d0);
  steps_ = 0;
  episode_return_ = 0.0;
  running_ = true;

  observe(obs);
  info = conditions_;
  info.distance_m = d_prev_;
}

// The episode's weather: the reset's mean wind, and when the task has a
// `weather:` block its draws (made after every other draw, in a fixed order).
// Gusts and wave phases are seeded from the episode's noise seed.
void WaypointEnv::start_weather(std::uint64_t episode_seed) {
  const TaskWeather& tw = task_->weather;
  WeatherSpec w;
  w.wind.speed_mps = conditions_.wind_speed_mps;
  w.wind.from_rad = conditions_.wind_from_rad;
  if (tw.enabled) {
    if (tw.gusty) {
      w.wind.model = WindModel::gusty;
      GustParams& g = w.wind.gusts;
      g.gust_intensity = draw(tw.gust_intensity);
      g.gust_time_constant_s = draw(tw.gust_time_constant_s);
      g.gust_cell_m = draw(tw.gust_cell_m);
      g.shift_std_rad = draw(tw.shift_std_rad);
      g.shift_time_constant_s = draw(tw.shift_time_constant_s);
    }
    WaveSpectrumParams& p = w.sea.shape;
    p.components = tw.wave_components;
    if (tw.sea == TaskWeather::Sea::from_wind) {
      w.sea.from_wind = true;
      w.sea.fetch_m = draw(tw.fetch_m);
    } else if (tw.sea == TaskWeather::Sea::explicit_spectrum) {
      p.significant_height_m = draw(tw.significant_height_m);
      p.peak_period_s = draw(tw.peak_period_s);
      p.from_deg = rad2deg(draw(tw.waves_from_rad));
    }
    w.current.speed_mps = draw(tw.current_speed_mps);
    w.current.to_rad = draw(tw.current_to_rad);
    p.seed = derive_seed(episode_seed, kWaveStream);
  }
  sim_.set_weather(Weather(w, derive_seed(episode_seed, kWeatherStream), model_->gravity));
  World& world = sim_.mutable_world();
  if (tw.sea == TaskWeather::Sea::explicit_spectrum)
    world.waves = make_wave_field(w.sea.shape, model_->gravity);
  else if (!w.sea.from_wind)
    world.waves = WaveField{};
}

namespace {

// base with the change's gust values.
GustParams with_gusts(GustParams g, const WeatherChange& c) {
  g.gust_intensity = c.gust_intensity.value_or(g.gust_intensity);
  g.gust_time_constant_s = c.gust_time_constant_s.value_or(g.gust_time_constant_s);
  g.gust_cell_m = c.gust_cell_m.value_or(g.gust_cell_m);
  g.shift_std_rad = c.shift_std_rad.value_or(g.shift_std_rad);
  g.shift_time_constant_s = c.shift_time_constant_s.value_or(g.shift_time_constant_s);
  return g;
}

}  // namespace

void check_weather_change(const WeatherChange& c) {
  check_gust_params(with_gusts(GustParams{}, c));  // the values given, the others valid
  check_wind(c.wind_speed_mps.value_or(0.0), c.wind_from_rad.value_or(0.0));
  check_current(c.current_speed_mps.value_or(0.0), c.current_to_rad.value_or(0.0));
}

// Every value is checked before anything changes: finite, and the files'
// lower bounds and gust rules; speeds have no upper bound here (a stress
// test may blow the boat over: the step flags the state, the env ends).
void WaypointEnv::set_weather(const WeatherChange& c) {
  check_weather_change(c);
  Weather& w = sim_.mutable_weather();
  World& world = sim_.mutable_world();
  const WeatherSpec& spec = w.spec();
  const double t = sim_.state().time_s;
  const bool wind = c.wind_speed_mps || c.wind_from_rad, current = c.current_speed_mps || c.current_to_rad;
  if (wind && (spec.wind.model == WindModel::timeseries || spec.wind.model == WindModel::guanabara))
    throw std::invalid_argument("weather: the mean wind of a timeseries / guanabara model follows its record");
  if (c.gust_intensity || c.gust_time_constant_s || c.gust_cell_m || c.shift_std_rad || c.shift_time_constant_s) {
    GustParams base = spec.wind.gusts;
    if (spec.wind.model == WindModel::constant) base.gust_intensity = 0.0, base.shift_std_rad = 0.0;
    w.set_gusts(with_gusts(base, c), t, sim_.position(), world);
  }
  if (wind)
    w.set_wind(c.wind_speed_mps.value_or(spec.wind.speed_mps), c.wind_from_rad.value_or(spec.wind.from_rad), t,
               sim_.position(), world);
  if (current)
    w.set_current(c.current_speed_mps.value_or(spec.current.speed_mps),
                  c.current_to_rad.value_or(spec.current.to_rad), t, world);
}

// The task's box (spec §9.4) in the start -> waypoint frame; none without
// obstacle_ahead_m; or the options' obstacles. Rebuilt per episode
// (allocates at reset only).
void WaypointEnv::place_obstacle(const ResetOptions& o, double bearing_rad) {
  if (o.obstacles) {
    obstacles_ = ObstacleSet(*o.obstacles);
    return;
  }
  if (!task_->obstacle.enabled || !o.obstacle_ahead_m) {
    obstacles_ = ObstacleSet();
    return;
  }
  const double a = *o.obstacle_ahead_m, l = o.obstacle_lateral_m.value_or(0.0);
  Obstacle box;
  box.shape = brisa::Box{0.5 * task_->obstacle.length_m, 0.5 * task_->obstacle.width_m};
  box.pose = Pose2{a * std::cos(bearing_rad) - l * std::sin(bearing_rad),
                   a * std::sin(bearing_rad) + l * std::cos(bearing_rad), bearing_rad};
  box.name = "box";
  obstacles_ = ObstacleSet({box});
}

// Hull contact along a physics step's move from `before` (at t0_s;
// check_motion(), so nothing passes through), and with check_before at
// `before` itself (the episode's start pose): the boat stops (velocities zeroed).
bool WaypointEnv::collided(const Pose2& before, double t0_s, bool check_before) {
  if (obstacles_.size() == 0) return false;
  const BoatState& s = sim_.state();
  const bool hit = (check_before && collisions_.check(obstacles_, before, t0_s).collided) ||
                   collisions_.check_motion(obstacles_, before, Pose2{s.eta[0], s.eta[1], s.eta[5]}, t0_s, s.time_s)
                       .collided;
  if (!hit) return false;
  sim_.mutable_state().nu.setZero();
  return true;
}

void WaypointEnv::observe(float* obs) {
  NavValues nav = nav_values(*model_, sim_.world(), sim_.state(), waypoint_);
  if (scans_) {
    const BoatState& s = sim_.state();
    scanner_.scan(obstacles_, s, rzyx(s.eta[3], s.eta[4], s.eta[5]), sim_.mutable_state().rng);
    nav.sectors_m = scanner_.reading().sectors_m;
  }
  nav_ = nav;
  write_observation(task_->observations, nav, sim_.state(), d_max_, obs);
  d_prev_ = nav.distance_m;
}

void WaypointEnv::check_step(const float* action) const {
  if (!running_) throw std::logic_error("step() without a running episode: call reset() first");
  for (std::size_t i = 0; i < task_->actions.size(); ++i)
    if (!std::isfinite(action[i]))
      throw std::invalid_argument("action[" + std::to_string(i) + "] = " + std::to_string(action[i]) +
                                  ": must be finite, in [-1, 1]");
}

void WaypointEnv::step(const float* action, float* obs, StepResult& out) {
  WaypointEnv* env = this;
  step_group(std::span<WaypointEnv* const>(&env, 1), &action, &obs, &out);
}

void WaypointEnv::step_group(std::span<WaypointEnv* const> envs, const float* const* actions, float* const* obs,
                             StepResult* out) {
  for (std::size_t i = 0; i < envs.size(); ++i) envs[i]->check_step(actions[i]);  // all before any change
  for (std::size_t g = 0; g < envs.size(); g += kBatchLanes) {
    const std::size_t n = std::min<std::size_t>(kBatchLanes, envs.size() - g);
    std::array<bool, kBatchLanes> hit{};
    for (std::size_t i = 0; i < n; ++i) envs[g + i]->set_command(actions[g + i]);
    // the boats still sailing this substep share one batched physics step
    for (int k = 0;; ++k) {
      std::array<Simulator*, kBatchLanes> sims;
      std::array<const Actuation*, kBatchLanes> commands;
      std::array<std::size_t, kBatchLanes> which;
      std::size_t m = 0;
      for (std::size_t i = 0; i < n; ++i) {
        WaypointEnv& e = *envs[g + i];
        if (k >= e.substeps_ || e.sim_.state().diverged || hit[i]) continue;
        sims[m] = &e.sim_;
        commands[m] = &e.command_;
        which[m++] = i;
      }
      if (m == 0) break;
      std::array<Pose2, kBatchLanes> before;
      std::array<double, kBatchLanes> t0;
      for (std::size_t q = 0; q < m; ++q) {
        const BoatState& s = sims[q]->state();
        before[q] = Pose2{s.eta[0], s.eta[1], s.eta[5]};
        t0[q] = s.time_s;
      }
      Simulator::step_batch(std::span<Simulator* const>(sims.data(), m),
                            std::span<const Actuation* const>(commands.data(), m));
      for (std::size_t q = 0; q < m; ++q) {
        WaypointEnv& e = *envs[g + which[q]];
        hit[which[q]] = e.collided(before[q], t0[q], e.steps_ == 0 && k == 0);
      }
    }
    for (std::size_t i = 0; i < n; ++i) envs[g + i]->finish_step(hit[i], obs[g + i], out[g + i]);
  }
}

void WaypointEnv::set_command(const float* action) {
  const TaskSpec& t = *task_;
  command_ = map_action(t.actions, t.propeller_mapping, *model_, action, command_);
  if (t.auto_sheet) command_.sheet_rad = 0.5 * std::abs(nav_.awa_rad);  // 0 head to wind, 90 deg running
}

void WaypointEnv::finish_step(bool hit, float* obs, StepResult& out) {
  const TaskSpec& t = *task_;
  const double d_prev = d_prev_;
  const BoatState& s = sim_.state();
  out = StepResult{};
  out.info = conditions_;
  ++steps_;
  if (s.diverged) {
    out.reward = -1.0;
    out.terminated = true;
    out.info.physics_diverged = true;
    for (std::size_t i = 0; i < obs_space_.dim(); ++i) obs[i] = 0.0f;
    out.info.distance_m = d_prev;
  } else {
    observe(obs);
    const RewardOutcome r =
        waypoint_reward(t.reward, d_prev, d_prev_, d_max_, static_cast<double>(s.propeller_level));
    out.reward = r.reward;
    const auto& sec = nav_.sectors_m;
    const LaserCollision& lc = t.laser_collision;
    const bool laser = lc.enabled && (std::min(sec[0], sec[4]) < lc.outer_m ||
                                      std::min({sec[1], sec[2], sec[3]}) < lc.inner_m);
    const double bearing = std::atan2(waypoint_.y(), waypoint_.x());
    const double off_line = std::abs(-std::sin(bearing) * s.eta[0] + std::cos(bearing) * s.eta[1]);
    const bool outside = t.lateral_limit_m > 0.0 && off_line > t.lateral_limit_m;
    const bool success = r.success && !hit;
    out.info.is_success = success;
    out.info.collided = !success && (hit || laser);
    out.terminated = success || r.too_far || hit || laser || outside;
    if (!success && !r.too_far && (hit || laser || outside)) out.reward = -1.0;  // failures end like D > D_max
    out.info.distance_m = d_prev_;
  }
  out.truncated = !out.terminated && steps_ >= t.max_episode_steps;
  episode_return_ += out.reward;
  out.info.episode_end = out.terminated || out.truncated;
  out.info.episode_return = episode_return_;
  out.info.episode_length = steps_;
  if (out.info.episode_end) running_ = false;
}

}  // namespace brisa::rl
