// Shared machinery of the validation experiments: the experiment's scenario
// file (data/validation/<id>.yaml) gives the boat's world, start and dt; the
// experiment sweeps its own parameters (levels, winds, angles) over it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/io/scenario.h"
#include "sim/simulator.h"
#include "validation/check.h"

namespace brisa::validation {

struct Context {
  const BoatModel* boat = nullptr;
  std::string validation_dir;  ///< holds the experiments' scenario files
  bool quick = false;          ///< the reduced set (`brisa validate --quick`)
  int* diverged_runs = nullptr;  ///< run_logged() counts the runs that diverged here (run_suite())
};

/// data/validation/<id>.yaml, parsed (throws InputError).
Scenario experiment_scenario(const Context& c, const std::string& id);

/// A simulator for the scenario (its world, dt and start pose, seed 0) with
/// the wind replaced by `wind_kn` from `wind_from_deg` when wind_kn >= 0.
Simulator make_sim(const Context& c, const Scenario& s, double wind_kn = -1.0, double wind_from_deg = 0.0);

/// Called before every physics step to set the commands.
using Controller = std::function<void(const Simulator&, Actuation&)>;

/// One logged instant.
struct Sample {
  double t_s = 0.0, north_m = 0.0, east_m = 0.0, heading_rad = 0.0, roll_rad = 0.0, pitch_rad = 0.0;
  double down_m = 0.0, u_mps = 0.0, v_mps = 0.0, r_radps = 0.0, rudder_rad = 0.0, boom_rad = 0.0;
  double aws_mps = 0.0, awa_rad = 0.0, kinetic_j = 0.0;
};

Sample sample_of(const Simulator& sim);

// Fields of a sample, for mean_after() and series().
inline double t_of(const Sample& s) { return s.t_s; }
inline double u_of(const Sample& s) { return s.u_mps; }
inline double north_of(const Sample& s) { return s.north_m; }
inline double east_of(const Sample& s) { return s.east_m; }

/// Steps for duration_s, logging every period_s (and at t = 0). Stops early
/// when the state diverges (the last sample then has the last finite state)
/// and counts it in c.diverged_runs.
std::vector<Sample> run_logged(const Context& c, Simulator& sim, double duration_s, double period_s,
                               const Controller& control);

/// Mean of f over the samples with t >= from_s.
double mean_after(const std::vector<Sample>& log, double from_s, double (*f)(const Sample&));

/// Autopilot helper: rudder to hold heading_rad with the default gains.
double hold(const Simulator& sim, double heading_rad);

/// Series y(x) of a log.
Series series(std::string label, const std::vector<Sample>& log, double (*x)(const Sample&),
              double (*y)(const Sample&));

}  // namespace brisa::validation
