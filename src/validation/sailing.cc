// Sailing experiments under a constant true wind in calm water: the tack
// (paper Fig. 23), heel (Fig. 24), surge vs apparent wind (Fig. 25) and the
// polar diagram. The boat heads north and the wind comes from the true wind
// angle (TWA) on the starboard side unless said otherwise; the heading is
// held by the autopilot (sim/actuators/autopilot.h).
#include <algorithm>
#include <cmath>
#include <string>

#include "core/units.h"
#include "validation/experiments.h"

namespace brisa::validation {

namespace {

double aws_of(const Sample& s) { return s.aws_mps; }
double abs_roll_deg(const Sample& s) { return std::abs(rad2deg(s.roll_rad)); }
double heading_deg(const Sample& s) { return rad2deg(wrap_pi(s.heading_rad)); }

struct SteadySail {
  double surge_mps = 0.0, aws_mps = 0.0, sheet_deg = 0.0;
  bool held = false;  ///< the autopilot held the course (mean |heading error| <= 5 deg)
};

constexpr double kHeldCourseDeg = 5.0;

// Heading north, wind tws_kn from twa_deg (starboard), sheet fixed; the
// average over the last `average_s` of `duration_s`.
SteadySail sail(const Context& c, const Scenario& s, double tws_kn, double twa_deg, double sheet_deg,
                double duration_s, double average_s) {
  Simulator sim = make_sim(c, s, tws_kn, twa_deg);
  BoatState start = sim.state();  // on the course from the start, whatever the scenario's heading
  start.eta[5] = 0.0;
  sim.reset(start);
  const auto log = run_logged(c, sim, duration_s, 0.5, [&](const Simulator& x, Actuation& a) {
    a.sheet_rad = deg2rad(sheet_deg);
    a.rudder_rad = hold(x, 0.0);
  });
  const double from = duration_s - average_s;
  const double error = mean_after(log, from, [](const Sample& p) { return std::abs(wrap_pi(p.heading_rad)); });
  return {mean_after(log, from, u_of), mean_after(log, from, aws_of), sheet_deg, error <= deg2rad(kHeldCourseDeg)};
}

SteadySail best_sail(const Context& c, const Scenario& s, double tws_kn, double twa_deg,
                     const std::vector<double>& sheets, double duration_s, double average_s) {
  // A point counts only where the course is held: a boat that cannot hold
  // it is not sailing at that angle (e.g. it falls off from head to wind).
  SteadySail best{0.0, 0.0, 0.0, false};
  for (double sheet : sheets) {
    const SteadySail p = sail(c, s, tws_kn, twa_deg, sheet, duration_s, average_s);
    if (p.held && (!best.held || p.surge_mps > best.surge_mps)) best = p;
  }
  return best;
}

// The close-hauled angle: the TWA of best upwind VMG, u cos(TWA), over 40-65 deg;
// NaN when the course is held at none of them.
double close_hauled_twa(const Context& c, const Scenario& s, double tws_kn) {
  const std::vector<double> sheets = c.quick ? std::vector<double>{0, 15, 30} : std::vector<double>{0, 10, 15, 20, 30};
  double best = -1e9, angle = std::nan("");
  for (double twa = 40.0; twa <= 65.0; twa += 5.0) {
    const SteadySail p = best_sail(c, s, tws_kn, twa, sheets, s.duration_s, 20.0);
    const double vmg = p.held ? p.surge_mps * std::cos(deg2rad(twa)) : -1e9;
    if (p.held && vmg > best) best = vmg, angle = twa;
  }
  return angle;
}

struct TackRun {
  double entry_mps = 0.0;
  bool success = false;
  std::vector<Sample> log;
};

// Close-hauled on port tack (heading = the pre-tack TWA, wind from 000,
// autopilot, sheet 15 deg) until helm_s; then the helm goes hard over
// (rudder -60 deg) until the bow is 10 deg past the wind; then the
// autopilot bears away to the new close-hauled heading (-45 deg).
TackRun tack_run(const Context& c, const Scenario& s, double tws_kn, double twa0_deg, double helm_s,
                 double duration_s) {
  const double before = deg2rad(twa0_deg), after = -deg2rad(45.0);
  Simulator sim = make_sim(c, s, tws_kn, 0.0);
  BoatState st = sim.state();
  st.eta[5] = before;
  sim.reset(st);
  bool through = false;
  double turned = 0.0, last = wrap_pi(before);  // the heading followed continuously (a turn to port lowers it)
  TackRun r;
  r.log = run_logged(c, sim, duration_s, 0.1, [&](const Simulator& x, Actuation& a) {
    const double t = x.state().time_s, psi = wrap_pi(x.state().eta[5]);
    a.sheet_rad = deg2rad(15.0);
    turned += wrap_pi(psi - last);
    last = psi;
    if (t < helm_s) {
      a.rudder_rad = hold(x, before);
      r.entry_mps = x.state().nu[0];
      return;
    }
    // through the wind by the bow: 10 deg past it to port (not round by the stern)
    through = through || wrap_pi(before) + turned <= -deg2rad(10.0);
    a.rudder_rad = through ? hold(x, after) : -deg2rad(60.0);
  });
  // settled on the new tack: the last 10 s within 20 deg of it, making way
  const double settle_from = duration_s - 10.0;
  bool settled = through;
  for (const auto& p : r.log)
    if (p.t_s >= settle_from) settled = settled && std::abs(wrap_pi(p.heading_rad - after)) < deg2rad(20.0);
  r.success = settled && mean_after(r.log, settle_from, u_of) > 0.2;
  return r;
}

}  // namespace

Experiment tack(const Context& c) {
  Experiment e{"tack", "Tacking from close-hauled (helm over at t = 40 s)", "paper Fig. 23", "", {}, {}, {}};
  const Scenario s = experiment_scenario(c, e.id);
  e.scenario = s.file;
  Panel hdg{"Heading through the tack (wind from 0)", "t [s]", "heading [deg]", "line", {}};
  Panel path{"Trajectories", "east [m]", "north [m]", "xy", {}};
  const std::vector<double> winds = c.quick ? std::vector<double>{6, 12} : std::vector<double>{4, 6, 8, 10, 12};
  double entry_12 = std::nan("");
  bool tacked_12 = false;
  for (double kn : winds) {
    const double close_hauled = close_hauled_twa(c, s, kn);  // best upwind VMG at this wind
    const TackRun r = tack_run(c, s, kn, std::isnan(close_hauled) ? 45.0 : close_hauled, 40.0, 80.0);
    e.values.push_back({"close_hauled_twa_" + format_value(kn) + "kn", close_hauled, "deg"});
    if (kn == 12.0) entry_12 = r.entry_mps, tacked_12 = r.success;
    e.values.push_back({"entry_speed_" + format_value(kn) + "kn", r.entry_mps, "m/s"});
    e.values.push_back({"success_" + format_value(kn) + "kn", r.success ? 1.0 : 0.0, "1"});
    hdg.series.push_back(series(format_value(kn) + " kn", r.log, t_of, heading_deg));
    path.series.push_back(series(format_value(kn) + " kn", r.log, east_of, north_of));
  }
  // The lowest entry speed at 12 kn: tacks from closer to the wind (slower)
  // and with the helm over earlier, while the boat still gathers way.
  double lowest = std::nan("");
  const std::vector<double> twas = c.quick ? std::vector<double>{50, 55, 60} : std::vector<double>{45, 47.5, 50, 52.5, 55, 60};
  const std::vector<double> helms = c.quick ? std::vector<double>{40} : std::vector<double>{10, 20, 40};
  Panel entry{"Tack outcome at 12 kn vs entry speed", "entry speed [m/s]", "tacked (1) or not (0)", "scatter",
              {{"12 kn", {}, {}}}};
  for (double twa : twas)
    for (double h : helms) {
      const TackRun r = tack_run(c, s, 12.0, twa, h, h + 40.0);
      entry.series[0].x.push_back(r.entry_mps);
      entry.series[0].y.push_back(r.success ? 1.0 : 0.0);
      if (r.success && !(r.entry_mps >= lowest)) lowest = r.entry_mps;
    }
  e.values.push_back({"lowest_successful_entry_speed_12kn", lowest, "m/s"});
  e.checks.push_back(at_most("tack.lowest_entry_speed_12kn",
                             "validation issue (real boat tacks from ~1.5 m/s; paper's Gazebo model needed >= 2.3 m/s)",
                             lowest, "m/s", 1.5));
  // reported, not checked: the rule is the lowest entry speed
  e.values.push_back({"tacks_from_close_hauled_12kn", tacked_12 ? 1.0 : 0.0, "1"});
  e.values.push_back({"close_hauled_entry_speed_12kn", entry_12, "m/s"});
  e.panels = {hdg, path, entry};
  return e;
}

Experiment heel(const Context& c) {
  Experiment e{"heel", "Heel under beam wind perpendicular to the sail plane (sheet in)", "paper Fig. 24", "", {}, {}, {}};
  const Scenario s = experiment_scenario(c, e.id);
  e.scenario = s.file;
  Panel p{"Heel angle", "t [s]", "|roll| [deg]", "line", {}};
  std::vector<double> steady, peak;
  for (double kn : {0.0, 20.0, 25.0, 30.0}) {
    Simulator sim = make_sim(c, s, kn, 90.0);
    const auto log = run_logged(c, sim, s.duration_s, 0.1, [](const Simulator& x, Actuation& a) {
      a.sheet_rad = 0.0;
      a.rudder_rad = hold(x, 0.0);
    });
    double m = 0.0;
    for (const auto& q : log) m = std::max(m, abs_roll_deg(q));
    steady.push_back(mean_after(log, s.duration_s - 10.0, abs_roll_deg));
    peak.push_back(m);
    e.values.push_back({"steady_heel_" + format_value(kn) + "kn", steady.back(), "deg"});
    e.values.push_back({"max_heel_" + format_value(kn) + "kn", m, "deg"});
    p.series.push_back(series(format_value(kn) + " kn", log, t_of, abs_roll_deg));
  }
  e.checks.push_back(at_most("heel.calm", "physics (upright at rest)", steady[0], "deg", 0.1));
  e.checks.push_back(rule("heel.grows_with_wind", "validation issue (paper Fig. 24)", steady[3], "deg",
                          "heel(20) < heel(25) < heel(30)", steady[1] < steady[2] && steady[2] < steady[3]));
  e.checks.push_back(at_most("heel.max_at_30kn", "core issue (does not capsize)", peak[3], "deg", 60.0));
  e.panels = {p};
  return e;
}

Experiment surge_vs_aws(const Context& c) {
  Experiment e{"surge_vs_aws", "Surge vs apparent wind speed on straight courses, best sheet", "paper Fig. 25", "",
               {}, {}, {}};
  const Scenario s = experiment_scenario(c, e.id);
  e.scenario = s.file;
  const std::vector<double> tws = c.quick ? std::vector<double>{2, 6} : std::vector<double>{2, 3, 4, 5, 6};
  const std::vector<double> twa = c.quick ? std::vector<double>{90, 150} : std::vector<double>{60, 90, 120, 150, 180};
  const std::vector<double> sheets = c.quick ? std::vector<double>{30, 60} : std::vector<double>{15, 30, 45, 60, 75, 90};
  Panel p{"Surge vs apparent wind speed", "apparent wind speed [m/s]", "surge [m/s]", "scatter", {}};
  Series mean{"mean over wind angles", {}, {}};
  for (double a : twa) p.series.push_back({"TWA " + format_value(a), {}, {}});
  for (double w : tws) {
    double su = 0.0, sa = 0.0;
    for (std::size_t i = 0; i < twa.size(); ++i) {
      const SteadySail r = best_sail(c, s, mps2kn(w), twa[i], sheets, s.duration_s, 20.0);
      p.series[i].x.push_back(r.aws_mps);
      p.series[i].y.push_back(r.surge_mps);
      su += r.surge_mps, sa += r.aws_mps;
    }
    mean.x.push_back(sa / twa.size());
    mean.y.push_back(su / twa.size());
    e.values.push_back({"mean_surge_tws_" + format_value(w) + "mps", mean.y.back(), "m/s"});
  }
  bool increasing = true;
  for (std::size_t i = 1; i < mean.y.size(); ++i) increasing = increasing && mean.y[i] > mean.y[i - 1];
  e.checks.push_back(rule("surge_vs_aws.mean_surge_grows_with_wind", "paper Fig. 25", mean.y.back(), "m/s",
                          "strictly increasing with the true wind speed", increasing));
  e.checks.push_back(at_least("surge_vs_aws.mean_surge_at_6mps", "paper §5.2.2 (worst case about 1 m/s)",
                              mean.y.back(), "m/s", 0.5));
  p.series.push_back(mean);
  e.panels = {p};
  return e;
}

Experiment polar(const Context& c) {
  Experiment e{"polar", "Polar diagram: steady speed over true wind angle, best sheet per point",
               "sailing practice; validation issue rules", "", {}, {}, {}};
  const Scenario s = experiment_scenario(c, e.id);
  e.scenario = s.file;
  const std::vector<double> winds = c.quick ? std::vector<double>{12} : std::vector<double>{4, 8, 12, 16};
  const std::vector<double> sheets = {0, 15, 30, 45, 60, 75, 90};
  Panel p{"Polar diagram", "true wind angle [deg]", "boat speed [m/s]", "polar", {}};
  for (double kn : winds) {
    std::vector<double> twa;
    for (double a : {0.0, 15.0}) twa.push_back(a);  // then every 5 deg from 20 to 60, every 15 to 180
    for (double a = 20.0; a <= 60.0; a += 5.0) twa.push_back(a);
    for (double a = 75.0; a <= 180.0; a += 15.0) twa.push_back(a);
    Series line{format_value(kn) + " kn", {}, {}};
    double best = -1e9, best_twa = 0.0, vmg_up = -1e9, vmg_down = -1e9;
    for (double a : twa) {
      const SteadySail r = best_sail(c, s, kn, a, sheets, s.duration_s, 30.0);
      line.x.push_back(a);
      line.y.push_back(r.surge_mps);
      if (r.surge_mps > best) best = r.surge_mps, best_twa = a;
      vmg_up = std::max(vmg_up, r.surge_mps * std::cos(deg2rad(a)));
      vmg_down = std::max(vmg_down, -r.surge_mps * std::cos(deg2rad(a)));
    }
    // The no-go angle: the optimum beat angle (best upwind VMG). Closer to the
    // wind the boat still creeps (the lowest angle where it holds its course
    // at >= 10 % of its best speed is reported too) but makes less progress
    // to windward: that zone is what a sailor, and the PID's tacking, avoids.
    double no_go = std::nan(""), creep = std::nan(""), best_vmg = -1e9;
    for (std::size_t i = 0; i < twa.size(); ++i) {
      const double vmg = line.y[i] * std::cos(deg2rad(twa[i]));
      if (twa[i] < 90.0 && vmg > best_vmg) best_vmg = vmg, no_go = twa[i];
      if (std::isnan(creep) && line.y[i] >= 0.1 * best) creep = twa[i];
    }
    double slowest_beyond = 1e9;
    for (std::size_t i = 0; i < twa.size(); ++i)
      if (twa[i] >= no_go) slowest_beyond = std::min(slowest_beyond, line.y[i]);
    const std::string k = format_value(kn) + "kn";
    e.values.push_back({"best_speed_" + k, best, "m/s"});
    e.values.push_back({"best_twa_" + k, best_twa, "deg"});
    e.values.push_back({"best_vmg_upwind_" + k, vmg_up, "m/s"});
    e.values.push_back({"best_vmg_downwind_" + k, vmg_down, "m/s"});
    e.values.push_back({"no_go_angle_" + k, no_go, "deg"});
    e.values.push_back({"lowest_angle_making_way_" + k, creep, "deg"});
    e.checks.push_back(in_range("polar.no_go_angle_" + k, "validation issue", no_go, "deg", 30.0, 60.0));
    e.checks.push_back(rule("polar.speed_positive_beyond_no_go_" + k, "validation issue", slowest_beyond, "m/s",
                            "> 0 for every TWA from the no-go angle to 180", slowest_beyond > 0.0));
    e.checks.push_back(in_range("polar.best_twa_" + k, "validation issue (best speed at a reach)", best_twa, "deg",
                                60.0, 150.0));
    p.series.push_back(line);
  }
  e.panels = {p};
  return e;
}

}  // namespace brisa::validation
