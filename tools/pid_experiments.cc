// brisa_pid_experiments [--quick]: the sailing PID's measured figures of
// docs/agents.md, each from a fixed set-up (no random draw is used):
//  1. the upwind VMG sweep (Eboat62-v0 via WaypointEnv, the course held at
//     each TWA and sheet) behind beat_angle_rad;
//  2. a forced change of tack on a beating boat (tack or gybe) behind
//     tack_min_surge_mps;
//  3. the wind sensor's AWA on a held course in the pid_triangle scenario's
//     sea and in calm water.
// The course is held by the sailing PID itself, steering at a waypoint 10 km
// away with beat_angle_rad = 0 (never beats, so it steers straight at it).
// --quick: a coarse sweep and fewer winds (the ctest check).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "agents/pid/pid_policy.h"
#include "core/units.h"
#include "rl/registry.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/scenario.h"
#include "sim/scenario_runner.h"

namespace {

using namespace brisa;
using agents::PidCommand;
using agents::PidMemory;
using agents::PidParams;
using agents::SailingPid;

constexpr const char* kTask = "Eboat62-v0";
constexpr double kFarM = 10000.0;  // the held course's waypoint distance [m]
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The sailing PID of a task, with the limits PidPolicy gives it.
SailingPid task_pid(const agents::PidTaskLayout& l, const rl::TaskSpec& t, const PidParams& p) {
  return SailingPid(p, agents::PidLimits{l.max_rudder_rad, l.max_sheet_rad, 0, t.control_period_s, l.max_distance_m});
}

PidParams course_holder() {
  PidParams p;
  p.beat_angle_rad = 0.0;
  return p;
}

// One WaypointEnv episode driven by a sailing PID; sheet_rad >= 0 replaces the PID's sheet.
struct Episode {
  std::unique_ptr<rl::WaypointEnv> env = rl::make_env(kTask);
  agents::PidTaskLayout layout = agents::PidTaskLayout::of(env->task());
  std::vector<float> obs = std::vector<float>(static_cast<std::size_t>(layout.obs_dim));
  std::vector<float> act = std::vector<float>(static_cast<std::size_t>(layout.act_dim));
  PidMemory memory;
  rl::StepResult result;

  void reset(const rl::ResetOptions& o) {
    rl::EnvInfo info;
    env->reset(0, o, obs.data(), info);
    memory = PidMemory{};
  }
  /// One control period; false when the episode has ended.
  bool step(const SailingPid& pid, double sheet_rad = -1.0) {
    PidCommand c = pid.step(layout.unscale(obs.data()), memory);
    if (sheet_rad >= 0.0) c.sheet_rad = sheet_rad;
    layout.write(c, act.data());
    env->step(act.data(), obs.data(), result);
    return !(result.terminated || result.truncated);
  }
  const BoatState& state() const { return env->simulator().state(); }
};

std::vector<double> range(double from, double to, double step) {
  std::vector<double> v;
  for (double x = from; x <= to + 1e-9; x += step) v.push_back(x);
  return v;
}

// ---- 1. Upwind VMG: course held 120 s at each TWA and sheet, mean surge of the last 40 s.
double vmg(Episode& e, const SailingPid& hold, double wind_mps, double twa_deg, double sheet_deg) {
  const double twa = deg2rad(twa_deg);
  rl::ResetOptions o;
  o.wind_speed_mps = wind_mps, o.wind_from_rad = 0.0, o.heading_rad = twa;
  o.waypoint_distance_m = kFarM, o.waypoint_bearing_rad = twa;
  e.reset(o);
  double sum = 0.0;
  int n = 0;
  for (int k = 1; k <= 60; ++k) {
    if (!e.step(hold, deg2rad(sheet_deg))) return kNaN;
    if (k > 40) sum += e.state().nu[0], ++n;
  }
  return sum / n * std::cos(twa);
}

// Returns false if a wind's best beat angle is outside 45-65 deg.
bool vmg_sweep(bool quick) {
  const std::vector<double> winds = quick ? std::vector<double>{2, 4, 6} : std::vector<double>{2, 3, 4, 5, 6};
  const std::vector<double> twas = quick ? range(40, 70, 5) : range(36, 80, 2);
  const std::vector<double> sheets = quick ? range(5, 45, 10) : range(0, 60, 5);
  Episode e;
  const SailingPid hold = task_pid(e.layout, e.env->task(), course_holder());
  std::printf("1. Upwind VMG u cos(TWA) [m/s], %s, wind from 0, course held 120 s, mean surge of the last 40 s,\n"
              "   best of sheets %g-%g deg (step %g)\n   TWA",
              kTask, sheets.front(), sheets.back(), sheets[1] - sheets[0]);
  for (double w : winds) std::printf("  %g m/s", w);
  std::printf("\n");
  std::vector<std::vector<double>> best(winds.size(), std::vector<double>(twas.size(), kNaN));
  for (std::size_t j = 0; j < twas.size(); ++j) {
    std::printf("   %3.0f", twas[j]);
    for (std::size_t i = 0; i < winds.size(); ++i) {
      for (double sh : sheets) {
        const double v = vmg(e, hold, winds[i], twas[j], sh);
        if (std::isfinite(v) && !(v <= best[i][j])) best[i][j] = v;
      }
      std::printf("  %7.3f", best[i][j]);
    }
    std::printf("\n");
  }
  std::printf("   wind  best TWA  best VMG  TWA within 2 %% of best  within 5 %%\n");
  bool ok = true;
  for (std::size_t i = 0; i < winds.size(); ++i) {
    std::size_t b = 0;
    for (std::size_t j = 0; j < twas.size(); ++j)
      if (best[i][j] > best[i][b] || !std::isfinite(best[i][b])) b = j;
    double lo[2] = {twas[b], twas[b]}, hi[2] = {twas[b], twas[b]};
    for (std::size_t j = 0; j < twas.size(); ++j)
      for (int t = 0; t < 2; ++t)
        if (best[i][j] >= (t ? 0.95 : 0.98) * best[i][b]) lo[t] = std::min(lo[t], twas[j]), hi[t] = std::max(hi[t], twas[j]);
    std::printf("   %4g  %8.0f  %8.3f  %22.0f-%.0f  %7.0f-%.0f\n", winds[i], twas[b], best[i][b], lo[0], hi[0], lo[1], hi[1]);
    ok = ok && twas[b] >= 45.0 && twas[b] <= 65.0 && best[i][b] > 0.0;
  }
  return ok;
}

// ---- 2. Forced change of tack: beating at -57 deg (wind from 0, the waypoint 100 m upwind), the
// tack side flipped after 60 s; steps until the heading is within 10 deg of the new course.
struct Change {
  double entry_surge = kNaN, upwind_m = kNaN;
  int steps = -1;  // -1: not made within 150 steps
  bool fell_back = false;  // a tack that stalled and gybed
};

Change change_tack(double wind_mps, bool tack) {
  Episode e;
  PidParams p;
  p.tack_min_surge_mps = tack ? 0.0 : std::numeric_limits<double>::infinity();
  const SailingPid pid = task_pid(e.layout, e.env->task(), p);
  rl::ResetOptions o;
  o.wind_speed_mps = wind_mps, o.wind_from_rad = 0.0, o.heading_rad = deg2rad(-57.0);
  e.reset(o);
  Change c;
  for (int k = 0; k < 30; ++k)
    if (!e.step(pid)) return c;
  e.memory.tack_side = -e.memory.tack_side;
  const double course = e.memory.tack_side * pid.params().beat_angle_rad;  // world = wind frame (wind from 0)
  c.entry_surge = e.state().nu[0];
  const double north0 = e.state().eta[0];
  for (int k = 1; k <= 150; ++k) {
    if (!e.step(pid)) return c;
    if (std::abs(wrap_pi(e.state().eta[5] - course)) < deg2rad(10.0)) {
      c.steps = k;
      c.upwind_m = e.state().eta[0] - north0;
      break;
    }
  }
  c.fell_back = e.memory.tack_failed;
  return c;
}

// Returns false if a tack from >= 1.25 m/s does not make the new course.
bool forced_changes(bool quick) {
  const std::vector<double> winds = quick ? std::vector<double>{4, 6} : std::vector<double>{2, 3, 4, 4.25, 4.5, 4.75, 5, 6};
  std::printf("\n2. Forced change of tack, %s, wind from 0, heading -57, tack side flipped after 60 s;\n"
              "   steps (2 s) until the heading is within 10 deg of the new course, upwind metres gained\n"
              "   wind  entry surge  tack: steps  upwind m  stalled->gybe   gybe: steps  upwind m\n",
              kTask);
  bool ok = true;
  for (auto w = winds.rbegin(); w != winds.rend(); ++w) {
    const Change t = change_tack(*w, true), g = change_tack(*w, false);
    std::printf("   %4g  %11.2f  %11d  %8.1f  %13s  %12d  %8.1f\n", *w, t.entry_surge, t.steps, t.upwind_m,
                t.fell_back ? "yes" : "no", g.steps, g.upwind_m);
    if (t.entry_surge >= 1.25) ok = ok && t.steps > 0 && !t.fell_back;
    ok = ok && g.steps > 0;
  }
  return ok;
}

// ---- 3. |AWA| at the wind sensor (the controller's input every 2 s from t = 60 s to 300 s) on a
// course held at TWA 57 deg on either tack in data/scenarios/pid_triangle.yaml, with its sea and
// without: sorted samples.
std::vector<double> held_course_awa(bool waves, int side) {
  Scenario s = load_scenario(std::string(BRISA_DATA_DIR) + "/scenarios/pid_triangle.yaml");
  s.waves.enabled = waves;
  s.duration_s = 300.0;
  s.start.heading_rad = wrap_pi(s.wind.from_rad + side * deg2rad(57.0));
  s.waypoints.points = {{kFarM * std::cos(s.start.heading_rad), kFarM * std::sin(s.start.heading_rad)}};
  const BoatModel model = load_boat(s.boat_file);
  agents::PidLimits lim;
  lim.max_rudder_rad = deg2rad(model.params.rudder.max_angle_deg);
  lim.max_sheet_rad = deg2rad(model.params.boom.max_angle_deg);
  lim.period_s = s.controller.period_s;
  const SailingPid hold(course_holder(), lim);
  PidMemory memory;
  std::vector<double> awa;
  ScenarioRunner runner(s, model, [&](const ControllerInput& in) {
    if (in.t_s >= 60.0) awa.push_back(rad2deg(std::abs(in.awa_rad)));
    const PidCommand c =
        hold.step({in.distance_m, in.bearing_rad, in.surge_mps, in.aws_mps, in.awa_rad, in.heading_rad}, memory);
    return Actuation{c.rudder_rad, c.sheet_rad, c.propeller};
  });
  runner.run([](const TrajectorySample&, const StepData&) {});
  std::sort(awa.begin(), awa.end());
  return awa;
}

double quantile(const std::vector<double>& sorted, double q) {
  return sorted.empty() ? kNaN : sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5)];
}

// Returns false if the sea does not widen the AWA's spread (10th-90th percentile) by 5 deg.
bool sea_awa() {
  std::printf("\n3. |AWA| at the wind sensor [deg], course held at TWA 57 deg, pid_triangle.yaml (10 kn from 0,\n"
              "   waves from 10), every 2 s from 60 s to 300 s\n"
              "   heading  water   min   10 %%  median  90 %%   max\n");
  bool ok = true;
  for (int side : {1, -1}) {
    double spread[2] = {};
    for (bool waves : {true, false}) {
      const std::vector<double> a = held_course_awa(waves, side);
      std::printf("   %7d  %-5s  %5.1f  %5.1f  %6.1f  %5.1f  %5.1f\n", side * 57, waves ? "sea" : "calm", quantile(a, 0),
                  quantile(a, 0.1), quantile(a, 0.5), quantile(a, 0.9), quantile(a, 1));
      spread[waves] = quantile(a, 0.9) - quantile(a, 0.1);
    }
    ok = ok && spread[1] > spread[0] + 5.0;
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The sailing PID's experiments of docs/agents.md (VMG sweep, forced tack / gybe, AWA in a sea)"};
  bool quick = false;
  app.add_flag("--quick", quick, "coarse sweep, fewer winds (a few seconds)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {  // --help: 0; a bad option: 2 (usage, as brisa)
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const bool vmg_ok = vmg_sweep(quick);
    const bool change_ok = forced_changes(quick);
    const bool awa_ok = sea_awa();
    std::printf("\nchecks: best beat angle in 45-65 deg at every wind: %s; tacks from >= 1.25 m/s make the course, "
                "gybes always: %s; the sea widens the AWA (10-90 %%) by > 5 deg: %s\n",
                vmg_ok ? "pass" : "FAIL", change_ok ? "pass" : "FAIL", awa_ok ? "pass" : "FAIL");
    return vmg_ok && change_ok && awa_ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "brisa_pid_experiments: error: %s\n", e.what());
    return 1;
  }
}
