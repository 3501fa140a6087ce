// Motor-driven manoeuvres in calm water and no wind: acceleration (paper
// Fig. 20), turning from rest (Fig. 21), the turning circle at full speed
// (Fig. 22; advance, transfer and tactical diameter as defined by the ITTC
// manoeuvring procedure 7.5-04-02-01), and the coast-down.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/units.h"
#include "validation/experiments.h"
#include "validation/geometry.h"

namespace brisa::validation {

namespace {

std::string level_label(int level) { return "level " + std::to_string(level); }

// The larger of two values, NaN if either is (std::max(a, NaN) is a).
double larger_or_nan(double a, double b) { return std::isnan(a) || std::isnan(b) ? std::nan("") : std::max(a, b); }

}  // namespace

Experiment acceleration(const Context& c) {
  Experiment e{"acceleration", "Acceleration from rest, propeller levels 1-5", "paper Fig. 20", "", {}, {}, {}};
  const Scenario s = experiment_scenario(c, e.id);
  e.scenario = s.file;
  Panel vs_t{"Surge vs time", "t [s]", "surge [m/s]", "line", {}};
  Panel vs_d{"Surge vs distance", "distance [m]", "surge [m/s]", "line", {}};
  std::vector<double> steady, t95;
  for (int level = 1; level <= 5; ++level) {
    Simulator sim = make_sim(c, s);
    const auto log = run_logged(c, sim, s.duration_s, 0.1, [&](const Simulator&, Actuation& a) { a.propeller = level; });
    const double u_ss = mean_after(log, s.duration_s - 5.0, u_of);
    double t = std::nan("");
    for (const auto& p : log)
      if (p.u_mps >= 0.95 * u_ss) {
        t = p.t_s;
        break;
      }
    steady.push_back(u_ss);
    t95.push_back(t);
    e.values.push_back({"steady_speed_" + level_label(level), u_ss, "m/s"});
    e.values.push_back({"t95_" + level_label(level), t, "s"});
    vs_t.series.push_back(series(level_label(level), log, t_of, u_of));
    vs_d.series.push_back(series(level_label(level), log, north_of, u_of));
  }
  Simulator astern = make_sim(c, s);
  const auto back = run_logged(c, astern, s.duration_s, 0.1, [](const Simulator&, Actuation& a) { a.propeller = -5; });
  const double u_back = mean_after(back, s.duration_s - 5.0, u_of);
  e.values.push_back({"steady_speed_level -5", u_back, "m/s"});

  const std::string core = "core issue (paper Fig. 20: ~3.5 m/s at level 5)";
  e.checks.push_back(in_range("acceleration.steady_speed_level5", core, steady[4], "m/s", 3.0, 4.0));
  e.checks.push_back(in_range("acceleration.steady_speed_level1", "core issue", steady[0], "m/s", 0.9, 1.8));
  bool increasing = true;
  for (int i = 1; i < 5; ++i) increasing = increasing && steady[i] > steady[i - 1];
  e.checks.push_back(rule("acceleration.steady_speed_increases_with_level", "core issue", steady[4], "m/s",
                          "strictly increasing over levels 1-5", increasing));
  e.checks.push_back(at_most("acceleration.t95_level5", "core issue (paper Fig. 20: ~10 s)", t95[4], "s", 15.0));
  e.checks.push_back(rule("acceleration.t95_level1_longer", "core issue (paper Fig. 20: ~20 s)", t95[0], "s",
                          "> t95 at level 5 (" + format_value(t95[4]) + " s)", t95[0] > t95[4]));
  e.checks.push_back(rule("acceleration.astern_slower", "core issue", u_back, "m/s",
                          "< 0 and |u| < level-5 ahead speed", u_back < 0.0 && -u_back < steady[4]));
  e.panels = {vs_t, vs_d};
  return e;
}

Experiment turning(const Context& c) {
  Experiment e{"turning", "Turning from rest, rudder +-60 deg, 15 s per level", "paper Fig. 21", "", {}, {}, {}};
  const Scenario s = experiment_scenario(c, e.id);
  e.scenario = s.file;
  Panel paths{"Trajectories (15 s from rest)", "east [m]", "north [m]", "xy", {}};
  std::vector<double> diameter_stbd, diameter_port;
  for (double rudder_deg : {60.0, -60.0}) {
    for (int level = 1; level <= 5; ++level) {
      Simulator sim = make_sim(c, s);
      const auto log = run_logged(c, sim, s.duration_s, 0.05, [&](const Simulator&, Actuation& a) {
        a.propeller = level;
        a.rudder_rad = deg2rad(rudder_deg);
      });
      std::vector<double> n, ea;  // the second half: the steady part of the turn
      for (const auto& p : log)
        if (p.t_s >= 0.5 * s.duration_s - 1e-9) n.push_back(p.north_m), ea.push_back(p.east_m);
      const double d = fitted_circle_diameter(n, ea);
      (rudder_deg > 0 ? diameter_stbd : diameter_port).push_back(d);
      const std::string side = rudder_deg > 0 ? "starboard" : "port";
      e.values.push_back({"diameter_" + side + "_" + level_label(level), d, "m"});
      std::vector<double> heading;
      for (const auto& p : log) heading.push_back(p.heading_rad);
      const double turned = unwrapped_heading_change(heading).back();
      if (level == 5)
        e.checks.push_back(rule("turning.direction_" + side, "core issue, docs/frames.md", rad2deg(turned), "deg",
                                rudder_deg > 0 ? "> +360 (rudder +60 turns to starboard: heading increases)"
                                               : "< -360 (rudder -60 turns to port)",
                                rudder_deg * turned > 0.0 && std::abs(turned) > 2.0 * kPi));
      paths.series.push_back(series(side + ", " + level_label(level), log, east_of, north_of));
    }
  }
  bool shrinks = true;
  for (int i = 1; i < 5; ++i)
    shrinks = shrinks && diameter_stbd[i] < diameter_stbd[i - 1] && diameter_port[i] < diameter_port[i - 1];
  e.checks.push_back(rule("turning.diameter_shrinks_with_level", "paper Fig. 21 (validation issue)",
                          diameter_stbd[4], "m", "strictly decreasing over levels 1-5, both sides", shrinks));
  e.checks.push_back(at_most("turning.diameter_level5", "core issue (paper Fig. 21: about the boat's size)",
                             larger_or_nan(diameter_stbd[4], diameter_port[4]), "m", 10.0));
  e.checks.push_back(in_range("turning.port_starboard_ratio_level5", "core issue (symmetric hull)",
                              diameter_stbd[4] / diameter_port[4], "1", 0.95, 1.05));
  Panel diam{"Turning diameter per level", "propeller level", "diameter [m]", "line", {}};
  diam.series.push_back({"rudder +60", {1, 2, 3, 4, 5}, diameter_stbd});
  diam.series.push_back({"rudder -60", {1, 2, 3, 4, 5}, diameter_port});
  e.panels = {paths, diam};
  return e;
}

Experiment turn_full_speed(const Context& c) {
  Experiment e{"turn_full_speed", "Turning circle at full speed (level 5, then rudder +60 deg)", "paper Fig. 22",
               "", {}, {}, {}};
  const Scenario s = experiment_scenario(c, e.id);
  e.scenario = s.file;
  const double approach_s = 30.0;
  Simulator sim = make_sim(c, s);
  const auto log = run_logged(c, sim, s.duration_s, 0.02, [&](const Simulator& x, Actuation& a) {
    a.propeller = 5;
    a.rudder_rad = x.state().time_s < approach_s ? hold(x, 0.0) : deg2rad(60.0);
  });
  std::size_t k0 = 0;
  while (k0 < log.size() && log[k0].t_s < approach_s) ++k0;
  std::vector<double> heading;
  for (std::size_t k = k0; k < log.size(); ++k) heading.push_back(log[k].heading_rad);
  const auto turned = unwrapped_heading_change(heading);
  const Sample& x0 = log[k0];
  double advance = std::nan(""), transfer = std::nan(""), tactical = std::nan("");
  std::vector<double> n, ea;
  for (std::size_t i = 0; i < turned.size(); ++i) {
    const Sample& p = log[k0 + i];
    if (std::isnan(advance) && turned[i] >= kPi / 2) advance = p.north_m - x0.north_m, transfer = p.east_m - x0.east_m;
    if (std::isnan(tactical) && turned[i] >= kPi) tactical = p.east_m - x0.east_m;
    if (turned[i] >= 2.0 * kPi) n.push_back(p.north_m), ea.push_back(p.east_m);  // steady turn
  }
  const double steady = fitted_circle_diameter(n, ea);
  e.values = {{"approach_speed", x0.u_mps, "m/s"}, {"advance", advance, "m"}, {"transfer", transfer, "m"},
              {"tactical_diameter", tactical, "m"}, {"steady_diameter", steady, "m"}};
  e.checks.push_back(in_range("turn_full_speed.approach_speed", "paper Fig. 22 (~3.5 m/s)", x0.u_mps, "m/s", 3.0, 4.0));
  e.checks.push_back(at_most("turn_full_speed.tactical_diameter", "core issue (turning diameter <= 10 m)",
                             tactical, "m", 10.0));
  e.checks.push_back(rule("turn_full_speed.advance_and_transfer_positive", "ITTC definitions (turn to starboard)",
                          advance, "m", "advance > 0 and transfer > 0", advance > 0.0 && transfer > 0.0));
  Panel path{"Trajectory (rudder at t = 30 s)", "east [m]", "north [m]", "xy", {}};
  path.series.push_back(series("level 5, rudder +60", log, east_of, north_of));
  e.panels = {path};
  return e;
}

Experiment coast_down(const Context& c) {
  Experiment e{"coast_down", "Coast-down from 2 m/s, no propeller, no wind", "physics: damping dissipates", "",
               {}, {}, {}};
  const Scenario s = experiment_scenario(c, e.id);
  e.scenario = s.file;
  Simulator sim = make_sim(c, s);
  const auto log = run_logged(c, sim, s.duration_s, 0.1, [](const Simulator&, Actuation&) {});
  double worst_rise = 0.0;
  for (std::size_t i = 1; i < log.size(); ++i) worst_rise = std::max(worst_rise, log[i].kinetic_j - log[i - 1].kinetic_j);
  e.values = {{"initial_speed", log.front().u_mps, "m/s"}, {"final_speed", log.back().u_mps, "m/s"},
              {"initial_kinetic_energy", log.front().kinetic_j, "J"}, {"final_kinetic_energy", log.back().kinetic_j, "J"}};
  e.checks.push_back(at_most("coast_down.max_kinetic_energy_rise", "physics (damping only removes energy)",
                             worst_rise, "J per 0.1 s", 1e-3));
  e.checks.push_back(at_most("coast_down.final_to_initial_speed", "physics (energy is dissipated)",
                             log.back().u_mps / log.front().u_mps, "1", 0.5));
  Panel p{"Coast-down", "t [s]", "surge [m/s]", "line", {}};
  p.series.push_back(series("surge", log, t_of, u_of));
  Panel k{"Kinetic energy", "t [s]", "T [J]", "line", {}};
  k.series.push_back(series("T = nu^T M nu / 2", log, t_of, [](const Sample& x) { return x.kinetic_j; }));
  e.panels = {p, k};
  return e;
}

}  // namespace brisa::validation
