#include "validation/runs.h"

#include <cmath>
#include <filesystem>

#include "core/rotation.h"
#include "core/units.h"
#include "sim/actuators/autopilot.h"
#include "sim/scenario_runner.h"
#include "sim/sensors/speed_log.h"
#include "sim/sensors/wind_sensor.h"

namespace brisa::validation {

Scenario experiment_scenario(const Context& c, const std::string& id) {
  return load_scenario((std::filesystem::path(c.validation_dir) / (id + ".yaml")).string());
}

Simulator make_sim(const Context& c, const Scenario& s, double wind_kn, double wind_from_deg) {
  World w = make_world(s, c.boat->gravity);
  if (wind_kn >= 0.0) w.wind.set_from(kn2mps(wind_kn), deg2rad(wind_from_deg));
  Simulator sim(*c.boat, w, s.dt_s);
  sim.reset(initial_state(*c.boat, s.start, s.seed));
  return sim;
}

Sample sample_of(const Simulator& sim) {
  const BoatState& s = sim.state();
  const Mat3 R = rzyx(s.eta[3], s.eta[4], s.eta[5]);
  const ApparentWind a = apparent_wind_at(sim.world(), s, R, sim.model().params.sensors.wind_sensor_m);
  Sample x;
  x.t_s = s.time_s;
  x.north_m = s.eta[0], x.east_m = s.eta[1], x.down_m = s.eta[2];
  x.roll_rad = s.eta[3], x.pitch_rad = s.eta[4], x.heading_rad = s.eta[5];
  x.u_mps = s.nu[0], x.v_mps = s.nu[1], x.r_radps = s.nu[5];
  x.rudder_rad = s.rudder_rad, x.boom_rad = s.boom_rad;
  x.aws_mps = a.speed_mps, x.awa_rad = a.angle_rad;
  x.kinetic_j = 0.5 * s.nu.dot((sim.model().m_rb + sim.model().m_a) * s.nu);  // T = nu^T M nu / 2 (Fossen 2021, §6)
  return x;
}

std::vector<Sample> run_logged(const Context& c, Simulator& sim, double duration_s, double period_s,
                               const Controller& control) {
  const auto steps = static_cast<long>(std::lround(duration_s / sim.dt()));
  const auto every = std::max(1L, static_cast<long>(std::lround(period_s / sim.dt())));
  std::vector<Sample> log{sample_of(sim)};
  Actuation a;
  for (long k = 1; k <= steps; ++k) {
    control(sim, a);
    sim.step(a);
    if (sim.state().diverged) {
      log.push_back(sample_of(sim));
      if (c.diverged_runs) ++*c.diverged_runs;
      break;
    }
    if (k % every == 0) log.push_back(sample_of(sim));
  }
  return log;
}

double mean_after(const std::vector<Sample>& log, double from_s, double (*f)(const Sample&)) {
  double sum = 0.0;
  int n = 0;
  for (const auto& s : log)
    if (s.t_s >= from_s - 1e-9) sum += f(s), ++n;
  return n > 0 ? sum / n : std::nan("");
}

double hold(const Simulator& sim, double heading_rad) {
  const BoatState& s = sim.state();
  return autopilot_rudder(AutopilotGains{}, heading_rad, s.eta[5], s.nu[5],
                          deg2rad(sim.model().params.rudder.max_angle_deg));
}

Series series(std::string label, const std::vector<Sample>& log, double (*x)(const Sample&),
              double (*y)(const Sample&)) {
  Series s{std::move(label), {}, {}};
  for (const auto& p : log) s.x.push_back(x(p)), s.y.push_back(y(p));
  return s;
}

}  // namespace brisa::validation
