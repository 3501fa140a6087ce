#include "sim/scenario_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/rng.h"
#include "core/rotation.h"
#include "core/units.h"
#include "sim/sensors/speed_log.h"
#include "sim/sensors/wind_sensor.h"

namespace brisa {

std::int64_t step_index(double t_s, double dt_s) {
  const double k = std::ceil(t_s / dt_s - 1e-6);
  if (!(k > 0.0)) return 0;
  return k < static_cast<double>(kNeverStep) ? static_cast<std::int64_t>(k) : kNeverStep;
}

World make_world(const Scenario& s, double gravity_mps2) {
  World w;
  w.wind.set_from(s.wind.speed_mps, s.wind.from_rad);
  w.wind.reference_height_m = s.wind.reference_height_m;
  w.wind.shear_exponent = s.wind.shear_exponent;
  w.current.set_to(s.current.speed_mps, s.current.to_rad);
  if (s.waves.enabled && !s.waves.from_wind) w.waves = make_wave_field(s.waves.spectrum, gravity_mps2);
  return w;
}

Scenario with_seed(Scenario s, std::uint64_t seed) {
  s.seed = seed;
  s.waves.spectrum.seed = derive_seed(seed, kWaveSeedStream);
  return s;
}

ScenarioRunner::ScenarioRunner(const Scenario& s, const BoatModel& m, WaypointController controller)
    : scenario_(s),
      sim_(m, make_world(s, m.gravity), s.dt_s),
      sensors_(m, s.origin_lat_deg, s.origin_lon_deg),
      obstacles_(s.obstacles) {
  if (s.controller.type == ControllerType::policy)
    throw std::invalid_argument("controller 'policy' is not supported yet");
  if (s.controller.type == ControllerType::pid) {
    if (!controller) throw std::invalid_argument("controller 'pid' needs a waypoint controller to run it");
    if (s.waypoints.points.empty()) throw std::invalid_argument("controller 'pid' needs waypoints");
    if (!(s.controller.period_s > 0.0)) throw std::invalid_argument("controller.period_s must be > 0");
    controller_ = std::move(controller);
    controller_steps_ = std::max<std::int64_t>(1, step_index(s.controller.period_s, s.dt_s));
  }
  if (!(s.dt_s > 0.0) || !(s.duration_s > 0.0) || !(s.output.log_period_s > 0.0))
    throw std::invalid_argument("dt_s, duration_s and output.log_period_s must be > 0");
  sim_.reset(initial_state(m, s.start, s.seed));
  sim_.set_weather(Weather(weather_spec(s), derive_seed(s.seed, kWeatherSeedStream), m.gravity));
  n_steps_ = step_index(s.duration_s, s.dt_s);
  for (const auto& c : s.controller.commands) command_steps_.push_back(step_index(c.t_s, s.dt_s));
  events_ = WeatherEvents(s.events, s.dt_s);
}

// Commands and events due at step k (both lists are sorted by time).
void ScenarioRunner::apply_due(std::int64_t k) {
  const auto& cmds = scenario_.controller.commands;
  for (; next_command_ < cmds.size() && command_steps_[next_command_] <= k; ++next_command_) {
    const ScriptedCommand& c = cmds[next_command_];
    if (c.rudder_rad) {
      command_.rudder_rad = *c.rudder_rad;
      heading_ref_rad_.reset();
    }
    if (c.heading_rad) heading_ref_rad_ = *c.heading_rad;
    if (c.sheet_rad) command_.sheet_rad = *c.sheet_rad;
    if (c.propeller) command_.propeller = *c.propeller;
  }
  events_.apply_due(k, sim_.position(), sim_.mutable_weather(), sim_.mutable_world());
}

// The waypoint controller, once per control period, from the state at step k.
void ScenarioRunner::apply_controller(std::int64_t k) {
  if (!controller_ || k % controller_steps_ != 0) return;
  const auto& wp = scenario_.waypoints.points;
  if (next_waypoint_ >= wp.size()) {  // done: rudder centred, sheet let go
    command_ = Actuation{0.0, deg2rad(sim_.model().params.boom.max_angle_deg), 0};
    return;
  }
  const BoatState& s = sim_.state();
  const World& w = sim_.world();
  const Mat3 R = rzyx(s.eta[3], s.eta[4], s.eta[5]);
  ControllerInput in;
  in.t_s = static_cast<double>(k) * scenario_.dt_s;
  in.waypoint = static_cast<int>(next_waypoint_);
  const double dn = wp[next_waypoint_].first - s.eta[0], de = wp[next_waypoint_].second - s.eta[1];
  in.distance_m = std::hypot(dn, de);
  in.bearing_rad = in.distance_m > 0.0 ? wrap_pi(std::atan2(de, dn) - s.eta[5]) : 0.0;
  in.surge_mps = surge_through_water(w, s, R);
  const ApparentWind a = apparent_wind_at(w, s, R, sim_.model().params.sensors.wind_sensor_m);
  in.aws_mps = a.speed_mps;
  in.awa_rad = a.angle_rad;
  in.heading_rad = s.eta[5];
  command_ = controller_(in);
}

// Waypoints are taken in order; several can be reached at the same instant.
void ScenarioRunner::update_waypoints() {
  const auto& wp = scenario_.waypoints;
  const BoatState& s = sim_.state();
  while (next_waypoint_ < wp.points.size()) {
    const auto& [n, e] = wp.points[next_waypoint_];
    if (std::hypot(s.eta[0] - n, s.eta[1] - e) > wp.tolerance_m) break;
    ++next_waypoint_;
  }
  stats_.waypoints_reached = static_cast<int>(next_waypoint_);
}

// Contact model (docs/world.md): the hull footprint is checked against every
// obstacle at the start and along each step's move from `before` (at t0_s;
// sub-divided so that nothing passes through, check_motion()); on a contact
// the boat stops (velocities zeroed) and the run ends there, flagged.
bool ScenarioRunner::check_collisions(const Pose2* before, double t0_s) {
  if (obstacles_.size() == 0) return false;
  const BoatState& s = sim_.state();
  const Pose2 now{s.eta[0], s.eta[1], s.eta[5]};
  const CollisionResult c = before ? collisions_.check_motion(obstacles_, *before, now, t0_s, s.time_s)
                                   : collisions_.check(obstacles_, now, s.time_s);
  if (!c.collided) return false;
  stats_.collided = true;
  stats_.collided_at_s = c.t_s;  // the check that found it (a sub-step of a coarse step), as the point
  stats_.collision_obstacle = c.obstacle;
  stats_.collision_point_ne = c.contact.point;
  BoatState& held = sim_.mutable_state();
  held.nu.setZero();
  held.boom_rate_radps = 0.0;
  return true;
}

// Sensors sample on their own clocks from every step's StepData (the forces
// of the step's start state), with the boat's noise stream; the ray scanner
// sees the scenario's obstacles (moving ones where they are at the state's
// time) with its own noise stream from the scenario seed.
void ScenarioRunner::update_sensors(std::int64_t k, const ScanSink& scans) {
  const Vec2* target = nullptr;
  Vec2 wp;
  if (next_waypoint_ < scenario_.waypoints.points.size()) {
    wp = Vec2(scenario_.waypoints.points[next_waypoint_].first, scenario_.waypoints.points[next_waypoint_].second);
    target = &wp;
  }
  sensors_.update_at(static_cast<double>(k) * scenario_.dt_s, sim_.model(), sim_.world(), sim_.state(), sim_.data(),
                     sim_.mutable_state().rng, target, &obstacles_);
  if (scans && sensors_.scanned_this_step()) scans(sensors_.scanner().reading());
}

// The true wind's from-direction now: the scenario's (or the last event's)
// for a constant wind; from the world's wind vector for the other models.
double ScenarioRunner::true_wind_from() const {
  if (scenario_.wind.model == WindModel::constant) return sim_.weather().spec().wind.from_rad;
  const Vec3& v = sim_.world().wind.velocity_ref_n;
  return v.head<2>().squaredNorm() > 0.0 ? wrap_2pi(std::atan2(-v.y(), -v.x())) : sim_.weather().now().mean_from_rad;
}

TrajectorySample ScenarioRunner::sample(std::int64_t k) {
  sim_.refresh_data();  // forces and flows of exactly the logged state
  TrajectorySample r = make_sample(sim_, static_cast<double>(k) * scenario_.dt_s, command_,
                                   true_wind_from(), stats_.waypoints_reached);
  r.sensors = sensors_.readings();
  r.collided = stats_.collided ? 1 : 0;
  return r;
}

const RunStats& ScenarioRunner::run(const RowSink& sink, const ScanSink& scans) {
  if (ran_) return stats_;
  ran_ = true;
  const auto t0 = std::chrono::steady_clock::now();
  // a period under dt logs every step once, as dt itself does (and never loops per row)
  const double dt = scenario_.dt_s, period = std::max(scenario_.output.log_period_s, dt);
  std::int64_t row = 0;                       // next row j, due at step_index(j * period)
  std::int64_t row_step = 0;
  std::int64_t k = 0;
  stats_.max_abs_roll_rad = std::abs(sim_.state().eta[3]);
  sensors_.reset(scenario_.seed);
  sim_.refresh_data();
  update_sensors(0, scans);  // first samples at t = 0
  const bool start_in_contact = check_collisions(nullptr, 0.0);  // then the t = 0 row is the last
  for (;; ++k) {
    apply_due(k);
    update_waypoints();
    apply_controller(k);
    if (k >= row_step) {
      sink(sample(k), sim_.data());
      ++stats_.rows;
      while (row_step <= k) row_step = step_index(static_cast<double>(++row) * period, dt);
    }
    if (k == n_steps_ || start_in_contact) break;
    const double n0 = sim_.state().eta[0], e0 = sim_.state().eta[1];
    const Pose2 before{n0, e0, sim_.state().eta[5]};
    const double t_before = sim_.state().time_s;
    if (heading_ref_rad_) {
      const BoatState& s = sim_.state();
      command_.rudder_rad = autopilot_rudder(scenario_.controller.autopilot, *heading_ref_rad_, s.eta[5],
                                             s.nu[5], deg2rad(sim_.model().params.rudder.max_angle_deg));
    }
    sim_.step(command_);
    const BoatState& s = sim_.state();
    if (s.diverged) {
      stats_.diverged = true;
      stats_.diverged_at_s = static_cast<double>(k) * dt;
      break;
    }
    update_sensors(k + 1, scans);
    stats_.distance_m += std::hypot(s.eta[0] - n0, s.eta[1] - e0);
    stats_.max_abs_roll_rad = std::max(stats_.max_abs_roll_rad, std::abs(s.eta[3]));
    if (check_collisions(&before, t_before)) {  // the contact's row is the last one
      ++k;
      sink(sample(k), sim_.data());
      ++stats_.rows;
      break;
    }
  }
  stats_.steps = k;
  stats_.simulated_s = static_cast<double>(k) * dt;
  stats_.final = sample(k);
  stats_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats_;
}

}  // namespace brisa
