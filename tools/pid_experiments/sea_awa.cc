// Table 3: the AWA in a sea, at the sensor and as the sheet's filter sees it.
#include <algorithm>
#include <cstdio>
#include <string>

#include "core/units.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/scenario.h"
#include "sim/scenario_runner.h"

#include "common.h"

namespace brisa::pid_experiments {

namespace {

// ---- 3. |AWA| at the wind sensor (the controller's input every 2 s from t = 60 s to 300 s) on a
// course held at TWA 57 deg on either tack in data/scenarios/pid_triangle.yaml, with its sea and
// without, and the apparent wind the sheet is trimmed to (the true wind low-passed in the world
// frame, wind_filter_s, combined with the surge): sorted samples.
struct SeaAwa {
  std::vector<double> sensor, filtered;  // |AWA| [deg]
};

SeaAwa held_course_awa(bool waves, int side) {
  Scenario s = load_scenario(brisa_data_dir() + "/scenarios/pid_triangle.yaml");
  s.waves.enabled = waves;
  s.duration_s = 300.0;
  s.start.heading_rad = wrap_pi(s.wind.from_rad + side * deg2rad(57.0));
  s.waypoints.points = {{kFarM * std::cos(s.start.heading_rad), kFarM * std::sin(s.start.heading_rad)}};
  const BoatModel model = load_boat(s.boat_file);
  const SailingPid hold(course_holder(), agents::boat_pid_limits(model.params, s.controller.period_s, false));
  PidMemory memory;
  SeaAwa awa;
  ScenarioRunner runner(s, model, [&](const ControllerInput& in) {
    agents::PidTrace tr;
    const PidCommand c = hold.step({in.distance_m, in.bearing_rad, in.surge_mps, in.aws_mps, in.awa_rad, in.heading_rad},
                                   memory, &tr);
    if (in.t_s >= 60.0) {
      awa.sensor.push_back(rad2deg(std::abs(in.awa_rad)));
      awa.filtered.push_back(rad2deg(std::abs(tr.sheet_awa_rad)));
    }
    return Actuation{c.rudder_rad, c.sheet_rad, c.propeller};
  });
  runner.run([](const TrajectorySample&, const StepData&) {});
  std::sort(awa.sensor.begin(), awa.sensor.end());
  std::sort(awa.filtered.begin(), awa.filtered.end());
  return awa;
}

}  // namespace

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

}  // namespace brisa::pid_experiments
