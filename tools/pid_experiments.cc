// brisa_pid_experiments [--quick]: the sailing PID's measured figures of
// docs/agents.md, each from a fixed set-up (no random draw is used):
//  1. the upwind VMG sweep (Eboat62-v0 via WaypointEnv, the course held at
//     each TWA and sheet) behind beat_angle_rad;
//  2. a forced change of tack on a beating boat (tack or gybe) behind
//     tack_min_surge_mps;
//  3. the wind sensor's AWA on a held course in the pid_triangle scenario's
//     sea and in calm water, and the filtered apparent wind the sheet uses;
//  4. bearing away at 4 m/s of wind with the rudder held at 30-60 deg (why
//     the heading loop stops at rudder_limit_rad = 35 deg);
//  5. the sheet polar (best fixed sheet at each TWA, 3 and 5 m/s of wind)
//     behind the sheet law |AWA| - 27 deg.
// The course is held by the sailing PID itself, steering at a waypoint 10 km
// away with beat_angle_rad = 0 (never beats, so it steers straight at it).
// --quick: coarse sweeps and fewer winds in tables 1, 2 and 5 (the ctest check).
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
  /// One control period; false when the episode has ended. sheet_rad >= 0 replaces the PID's
  /// sheet, a finite rudder_rad its rudder.
  bool step(const SailingPid& pid, double sheet_rad = -1.0, double rudder_rad = kNaN) {
    PidCommand c = pid.step(layout.unscale(obs.data()), memory);
    if (sheet_rad >= 0.0) c.sheet_rad = sheet_rad;
    if (std::isfinite(rudder_rad)) c.rudder_rad = rudder_rad;
    layout.write(c, act.data());
    env->step(act.data(), obs.data(), result);
    return !(result.terminated || result.truncated);
  }
  const BoatState& state() const { return env->simulator().state(); }
  /// |AWA| the controller reads now (the wind sensor, via the observation) [rad].
  double awa() const { return std::abs(layout.unscale(obs.data()).awa_rad); }
};

std::vector<double> range(double from, double to, double step) {
  std::vector<double> v;
  for (double x = from; x <= to + 1e-9; x += step) v.push_back(x);
  return v;
}

// ---- 1. Upwind VMG: course held 120 s at each TWA and sheet, mean surge of the last 40 s.
struct Held {
  double surge = kNaN, awa_deg = kNaN;  // means of the last 40 s
};

// sheet_deg < 0: the holding PID's own sheet.
Held held_course(Episode& e, const SailingPid& hold, double wind_mps, double twa_deg, double sheet_deg) {
  const double twa = deg2rad(twa_deg);
  rl::ResetOptions o;
  o.wind_speed_mps = wind_mps, o.wind_from_rad = 0.0, o.heading_rad = twa;
  o.waypoint_distance_m = kFarM, o.waypoint_bearing_rad = twa;
  e.reset(o);
  double sum = 0.0, awa = 0.0;
  int n = 0;
  for (int k = 1; k <= 60; ++k) {
    if (!e.step(hold, sheet_deg >= 0.0 ? deg2rad(sheet_deg) : -1.0)) return {};
    if (k > 40) sum += e.state().nu[0], awa += e.awa(), ++n;
  }
  return {sum / n, rad2deg(awa / n)};
}

double vmg(Episode& e, const SailingPid& hold, double wind_mps, double twa_deg, double sheet_deg) {
  return held_course(e, hold, wind_mps, twa_deg, sheet_deg).surge * std::cos(deg2rad(twa_deg));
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
// without, and the apparent wind the sheet is trimmed to (the true wind low-passed in the world
// frame, wind_filter_s, combined with the surge): sorted samples.
struct SeaAwa {
  std::vector<double> sensor, filtered;  // |AWA| [deg]
};

SeaAwa held_course_awa(bool waves, int side) {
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
  SeaAwa awa;
  ScenarioRunner runner(s, model, [&](const ControllerInput& in) {
    agents::PidTrace tr;
    const PidCommand c = hold.step({in.distance_m, in.bearing_rad, in.surge_mps, in.aws_mps, in.awa_rad, in.heading_rad},
                                   memory, &tr);
    if (in.t_s >= 60.0) {
      awa.sensor.push_back(rad2deg(std::abs(in.awa_rad)));
      const double t = tr.true_wind_angle_rad, w = tr.true_wind_mps;  // as SailingPid::step trims
      awa.filtered.push_back(rad2deg(std::abs(std::atan2(w * std::sin(t), w * std::cos(t) + in.surge_mps))));
    }
    return Actuation{c.rudder_rad, c.sheet_rad, c.propeller};
  });
  runner.run([](const TrajectorySample&, const StepData&) {});
  std::sort(awa.sensor.begin(), awa.sensor.end());
  std::sort(awa.filtered.begin(), awa.filtered.end());
  return awa;
}

double quantile(const std::vector<double>& sorted, double q) {
  return sorted.empty() ? kNaN : sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5)];
}

// Returns false if the sea does not widen the sensor's AWA spread (10th-90th percentile) by 5 deg;
// filter_ok: in the sea the filtered AWA's spread is over 10 deg narrower than the sensor's.
bool sea_awa(bool& filter_ok) {
  std::printf("\n3. |AWA| [deg], course held at TWA 57 deg, pid_triangle.yaml (10 kn from 0, waves from 10),\n"
              "   every 2 s from 60 s to 300 s: at the wind sensor, and filtered (the apparent wind the sheet\n"
              "   uses: true wind low-passed with wind_filter_s = 10 s, plus the surge)\n"
              "   heading  water  AWA        min   10 %%  median  90 %%   max  10-90 %%\n");
  bool ok = true;
  filter_ok = true;
  for (int side : {1, -1}) {
    double spread[2] = {}, filtered_sea = kNaN;
    for (bool waves : {true, false}) {
      const SeaAwa a = held_course_awa(waves, side);
      for (const std::vector<double>* v : {&a.sensor, &a.filtered}) {
        const double w = quantile(*v, 0.9) - quantile(*v, 0.1);
        std::printf("   %7d  %-5s  %-8s  %5.1f  %5.1f  %6.1f  %5.1f  %5.1f  %7.1f\n", side * 57, waves ? "sea" : "calm",
                    v == &a.sensor ? "sensor" : "filtered", quantile(*v, 0), quantile(*v, 0.1), quantile(*v, 0.5),
                    quantile(*v, 0.9), quantile(*v, 1), w);
        if (v == &a.sensor) spread[waves] = w;
        else if (waves) filtered_sea = w;
      }
    }
    ok = ok && spread[1] > spread[0] + 5.0;
    filter_ok = filter_ok && filtered_sea < spread[1] - 10.0;
  }
  return ok;
}

// ---- 4. Rudder angle when bearing away slowly: close-hauled at TWA 57 deg (heading -57, wind from 0)
// for 60 s, then the rudder held at a fixed angle to bear away (to port), the PID's sheet.
struct BearAway {
  double entry_surge = kNaN;
  std::vector<double> twa_deg, surge;  // after each step of the held rudder
};

BearAway bear_away(double wind_mps, double rudder_deg, int steps) {
  Episode e;
  const SailingPid hold = task_pid(e.layout, e.env->task(), course_holder());
  rl::ResetOptions o;
  o.wind_speed_mps = wind_mps, o.wind_from_rad = 0.0, o.heading_rad = deg2rad(-57.0);
  o.waypoint_distance_m = kFarM, o.waypoint_bearing_rad = deg2rad(-57.0);
  e.reset(o);
  BearAway b;
  for (int k = 0; k < 30; ++k)
    if (!e.step(hold)) return b;
  b.entry_surge = e.state().nu[0];
  double twa = 57.0, prev = e.state().eta[5];
  for (int k = 0; k < steps; ++k) {
    if (!e.step(hold, -1.0, -deg2rad(rudder_deg))) break;
    twa -= rad2deg(wrap_pi(e.state().eta[5] - prev));  // bearing away: the heading decreases
    prev = e.state().eta[5];
    b.twa_deg.push_back(twa);
    b.surge.push_back(e.state().nu[0]);
  }
  return b;
}

// Returns false if the 30 deg rudder does not reach downwind within 30 s, or the 60 deg rudder
// turns (10-20 s) at more than half the 30 deg rudder's rate.
bool rudder_turns() {
  constexpr int kSteps = 40;  // 80 s of held rudder
  std::printf("\n4. Bearing away with a fixed rudder, %s, 4 m/s of wind from 0: close-hauled (heading -57, TWA 57,\n"
              "   the PID holding it) for 60 s, then the rudder held to port for %d s, the PID's sheet; TWA [deg]\n"
              "   (past 180: gybed) after t s of held rudder, turn rate and surge over t = 10-20 s\n"
              "   rudder  entry surge  TWA t=4   t=10   t=20   t=40  rate 10-20 s  surge 10-20 s  TWA 180 at t\n",
              kTask, 2 * kSteps);
  bool ok = true;
  double rate30 = kNaN;
  for (double r : {30.0, 35.0, 45.0, 60.0}) {
    const BearAway b = bear_away(4.0, r, kSteps);
    if (b.twa_deg.size() < kSteps) return false;
    const auto at = [&](int t_s) { return b.twa_deg[static_cast<std::size_t>(t_s / 2 - 1)]; };
    const double rate = (at(20) - at(10)) / 10.0;
    double surge = 0.0;
    for (int t = 12; t <= 20; t += 2) surge += b.surge[static_cast<std::size_t>(t / 2 - 1)] / 5.0;
    int downwind = -1;
    for (std::size_t k = 0; k < b.twa_deg.size() && downwind < 0; ++k)
      if (b.twa_deg[k] >= 180.0) downwind = 2 * static_cast<int>(k + 1);
    char down[16] = "not in 80 s";
    if (downwind > 0) std::snprintf(down, sizeof down, "%d s", downwind);
    std::printf("   %6.0f  %11.2f  %7.1f  %5.1f  %5.1f  %5.1f  %7.1f deg/s  %9.2f m/s  %12s\n", r, b.entry_surge,
                at(4), at(10), at(20), at(40), rate, surge, down);
    if (r == 30.0) rate30 = rate, ok = ok && downwind > 0 && downwind <= 30;
    if (r == 60.0) ok = ok && rate < 0.5 * rate30;
  }
  return ok;
}

// ---- 5. Sheet polar: the course held 120 s at each TWA and fixed sheet (table 1's set-up), the
// best sheet by mean surge of the last 40 s, against the PID's law clamp(|AWA| - 27, 0, 65) and
// the original's |AWA| / 2 (|AWA|: the mean of the last 40 s at the best sheet).
PidParams original_sheet() {
  PidParams p = course_holder();
  p.sheet_gain = 0.5, p.sheet_offset_rad = 0.0, p.sheet_max_rad = deg2rad(90.0);
  return p;
}

// Returns false if close-hauled (TWA 50 deg at 5 m/s) the best sheet is not nearer |AWA| - 27
// than |AWA| / 2, or the PID's law is not faster there than the original's.
bool sheet_polar(bool quick) {
  const std::vector<double> winds = quick ? std::vector<double>{5} : std::vector<double>{3, 5};
  const std::vector<double> twas = quick ? std::vector<double>{50, 90} : range(30, 180, 10);
  Episode e;
  const SailingPid hold = task_pid(e.layout, e.env->task(), course_holder());
  const SailingPid orig = task_pid(e.layout, e.env->task(), original_sheet());
  const double max_sheet = std::floor(rad2deg(e.layout.max_sheet_rad) + 1e-9);
  const std::vector<double> sheets = range(0, quick ? 60 : max_sheet, 5);
  std::printf("\n5. Sheet polar, %s, wind from 0, course held 120 s at each TWA and sheet (%g-%g deg, step 5),\n"
              "   mean surge u [m/s] and |AWA| [deg] of the last 40 s; law = clamp(|AWA| - 27, 0, 65) at the best\n"
              "   sheet's AWA; u law / u orig: the PID's own sheet |AWA| - 27 / the original's |AWA| / 2 each step\n"
              "   wind  TWA  |AWA|  best sheet  u best  sheets within 2 %%   law  |AWA|/2  u law  u orig\n",
              kTask, sheets.front(), sheets.back());
  bool ok = true;
  double u10 = kNaN, u20 = kNaN, worst = -1.0, worst_wind = kNaN, worst_twa = kNaN;
  for (double w : winds) {
    for (double twa : twas) {
      std::vector<Held> h;
      std::size_t b = 0;
      for (std::size_t i = 0; i < sheets.size(); ++i) {
        h.push_back(held_course(e, hold, w, twa, sheets[i]));
        if (!(h[i].surge <= h[b].surge)) b = i;
      }
      double lo = sheets[b], hi = sheets[b];
      for (std::size_t i = 0; i < sheets.size(); ++i)
        if (h[i].surge >= 0.98 * h[b].surge) lo = std::min(lo, sheets[i]), hi = std::max(hi, sheets[i]);
      const double awa = h[b].awa_deg, law = std::clamp(awa - 27.0, 0.0, 65.0);
      const Held pid = held_course(e, hold, w, twa, -1.0), old = held_course(e, orig, w, twa, -1.0);
      std::printf("   %4g  %3.0f  %5.1f  %10.0f  %6.3f  %14.0f-%-3.0f  %4.1f  %7.1f  %5.3f  %6.3f\n", w, twa, awa,
                  sheets[b], h[b].surge, lo, hi, law, awa / 2.0, pid.surge, old.surge);
      if (std::abs(sheets[b] - law) > worst) worst = std::abs(sheets[b] - law), worst_wind = w, worst_twa = twa;
      if (w == 5 && twa == 50) {
        ok = ok && std::abs(sheets[b] - law) < std::abs(sheets[b] - awa / 2.0) && pid.surge > old.surge;
        for (std::size_t i = 0; i < sheets.size(); ++i) {
          if (sheets[i] == 10) u10 = h[i].surge;
          if (sheets[i] == 20) u20 = h[i].surge;
        }
      }
    }
  }
  std::printf("   best sheet - law: largest |difference| %.1f deg (%g m/s, TWA %.0f)\n"
              "   5 m/s, TWA 50: u %.3f m/s with sheet 10 deg, %.3f with 20 deg\n",
              worst, worst_wind, worst_twa, u10, u20);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The sailing PID's experiments of docs/agents.md (VMG sweep, forced tack / gybe, AWA in a sea, "
               "rudder angle bearing away, sheet polar)"};
  bool quick = false;
  app.add_flag("--quick", quick, "coarse sweeps, fewer winds (a few seconds)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {  // --help: 0; a bad option: 2 (usage, as brisa)
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const bool vmg_ok = vmg_sweep(quick);
    const bool change_ok = forced_changes(quick);
    bool filter_ok = false;
    const bool awa_ok = sea_awa(filter_ok);
    const bool rudder_ok = rudder_turns();
    const bool sheet_ok = sheet_polar(quick);
    std::printf("\nchecks: best beat angle in 45-65 deg at every wind: %s; tacks from >= 1.25 m/s make the course, "
                "gybes always: %s; the sea widens the AWA (10-90 %%) by > 5 deg: %s; the filter narrows it by > 10 deg: "
                "%s; at 4 m/s 30 deg of rudder is downwind in <= 30 s, 60 deg turns at < half its rate: %s; "
                "close-hauled the best sheet is nearer |AWA| - 27 than |AWA|/2, which is slower: %s\n",
                vmg_ok ? "pass" : "FAIL", change_ok ? "pass" : "FAIL", awa_ok ? "pass" : "FAIL",
                filter_ok ? "pass" : "FAIL", rudder_ok ? "pass" : "FAIL", sheet_ok ? "pass" : "FAIL");
    return vmg_ok && change_ok && awa_ok && filter_ok && rudder_ok && sheet_ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "brisa_pid_experiments: error: %s\n", e.what());
    return 1;
  }
}
