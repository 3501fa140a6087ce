// brisa weather SCENARIO: the scenario's weather at its start position (an
// anchored observer, no boat) as CSV: wind at the reference height, its mean,
// the wind-coupled sea, the elevation there and the current (docs/weather.md).
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <sys/stat.h>

#include "apps/cli/cli_common.h"
#include "core/rng.h"
#include "core/units.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/number_text.h"
#include "sim/io/scenario.h"
#include "sim/scenario_runner.h"
#include "sim/weather_events.h"

namespace brisa::cli {

namespace {

struct WeatherArgs {
  std::string scenario, out;
  double duration_s = -1.0, period_s = 1.0;
};

// A compass direction as the CSV prints it (two decimals): in [0, 360), so
// -0 and a value that rounds to 360.00 print as 0.
double compass_2dp(double rad) {
  const double d = compass_deg(rad);
  return d >= 359.995 ? 0.0 : d + 0.0;
}

double from_deg(const Vec3& v) { return compass_2dp(std::atan2(-v.y(), -v.x())); }

// The scenario's weather, built (and so checked) before any output is opened.
struct WeatherRun {
  World world;
  Weather weather;
};
WeatherRun start_weather(const Scenario& s, const BoatModel& model) {
  WeatherRun r{make_world(s, model.gravity),
               Weather(weather_spec(s), derive_seed(s.seed, kWeatherSeedStream), model.gravity)};
  r.weather.start(0.0, Vec2(s.start.north_m, s.start.east_m), r.world);
  return r;
}

// The rows into f; std::invalid_argument when an event's weather is rejected.
void write_rows(const Scenario& s, WeatherRun& run, double duration, double period_s, std::FILE* f) {
  World& world = run.world;
  Weather& w = run.weather;
  const Vec2 at(s.start.north_m, s.start.east_m);
  std::fprintf(f, "t_s,tws_mps,twd_deg,mean_tws_mps,mean_twd_deg,hs_m,tp_s,sea_from_deg,elevation_m,"
                  "current_mps,current_to_deg\n");
  const std::int64_t n = step_index(duration, s.dt_s), every = std::max<std::int64_t>(1, step_index(period_s, s.dt_s));
  WeatherEvents events(s.events, s.dt_s);
  for (std::int64_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * s.dt_s;
    events.apply_due(k, at, w, world);
    w.advance(t, at, world);
    if (k % every != 0) continue;
    const WeatherNow now = w.now();
    const Vec3& v = world.wind.velocity_ref_n;
    const Vec3& c = world.current.velocity_n;
    std::fprintf(f, "%.2f,%.4f,%.2f,%.4f,%.2f,%.4f,%.3f,%.2f,%.4f,%.4f,%.2f\n", t, v.norm(),
                 v.norm() > 0.0 ? from_deg(v) : compass_2dp(now.mean_from_rad), now.mean_speed_mps,
                 compass_2dp(now.mean_from_rad), significant_height(world.waves), now.sea_tp_s,
                 compass_2dp(now.sea_from_rad), elevation(world.waves, at.x(), at.y(), t), c.norm(),
                 compass_2dp(std::atan2(c.y(), c.x())));
  }
}

constexpr double kMaxWeatherDuration_s = 2592000.0;  // 30 days

int run_weather(const WeatherArgs& a) {
  const Scenario s = load_scenario(a.scenario);
  const BoatModel model = load_boat(s.boat_file);
  const double duration = a.duration_s >= 0.0 ? a.duration_s : s.duration_s;
  if (duration > kMaxWeatherDuration_s) {
    print_error("brisa weather samples at most 30 days (2592000 s): " + s.file + "'s duration_s is " +
                format_number(s.duration_s) + " s; give a shorter --duration");
    return kUsage;
  }
  std::optional<WeatherRun> run;
  try {
    run.emplace(start_weather(s, model));
  } catch (const std::invalid_argument& e) {  // as brisa sim and brisa check: the input's fault; nothing written
    print_error(s.file + ": " + e.what());
    return kBadInput;
  }
  std::FILE* f = a.out.empty() ? stdout : std::fopen(a.out.c_str(), "w");  // through links, keeping the mode
  if (!f) throw std::runtime_error("cannot write " + a.out + " (" + std::strerror(errno) + ")");
  const std::string name = a.out.empty() ? "standard output" : a.out;
  int rc = kOk;
  try {
    write_rows(s, *run, duration, a.period_s, f);
  } catch (const std::invalid_argument& e) {  // an event's weather
    print_error(s.file + ": " + e.what());
    rc = kBadInput;
  }
  const bool written = std::fflush(f) == 0 && !std::ferror(f);
  const bool closed = f == stdout || std::fclose(f) == 0;
  if ((rc != kOk || !(written && closed)) && !a.out.empty()) {
    // no partial plain file (a device, pipe or link is left: never /dev/full, never a link's target)
    struct stat st {};
    if (::lstat(a.out.c_str(), &st) == 0 && S_ISREG(st.st_mode)) std::remove(a.out.c_str());
  }
  if (rc == kOk && !(written && closed)) throw std::runtime_error("cannot write " + name);
  return rc;
}

}  // namespace

Action add_weather_command(CLI::App& app) {
  auto a = std::make_shared<WeatherArgs>();
  CLI::App* sub = app.add_subcommand("weather", "Print a scenario's weather at its start position as CSV (no boat)");
  sub->add_option("SCENARIO", a->scenario, "Scenario file (YAML)")->required()->type_name("FILE");
  sub->add_option("--duration", a->duration_s, "Seconds to sample, at most 30 days (default: the scenario's duration)")
      ->check(number_in(0.0, kMaxWeatherDuration_s));
  sub->add_option("--period", a->period_s, "Seconds between rows (default 1)")->check(number_in(1e-3, 2592000.0));
  sub->add_option("--out", a->out, "CSV file (default: standard output)")->type_name("FILE");
  return [a] { return run_weather(*a); };
}

}  // namespace brisa::cli
