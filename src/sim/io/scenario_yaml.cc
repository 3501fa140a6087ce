// Scenario files (SCENARIO_FORMAT.md, version 1): file units (degrees, knots)
// converted to the SI fields of Scenario; every problem collected, then
// thrown together in one InputError.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>

#include "core/rng.h"
#include "core/units.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/number_text.h"
#include "sim/io/scenario.h"
#include "sim/io/yaml_reader.h"
#include "sim/weather/weather.h"
#include "sim/weather/wind_series_csv.h"

namespace brisa {

namespace {

// speed_mps | speed_kn, in m/s. `required`: exactly one; else at most one.
std::optional<double> read_speed(YamlMap& m, bool required) {
  const bool mps = m.has("speed_mps"), kn = m.has("speed_kn");
  if (mps && kn) {
    m.take("speed_mps");
    m.take("speed_kn");
    m.diagnostics().add(std::max(m.line("speed_mps"), m.line("speed_kn")), m.path(), "",
                        required ? "give exactly one of speed_mps, speed_kn"
                                 : "give only one of speed_mps, speed_kn");
    return std::nullopt;
  }
  double v = 0.0;
  const char* key = mps ? "speed_mps" : "speed_kn";
  if ((mps || kn) && m(key, v, Rule::nonnegative())) {
    const double speed_mps = mps ? v : kn2mps(v);
    if (speed_mps <= kMaxWindSpeed_mps) return speed_mps;
    m.error(key, "must be <= 100 m/s (194 kn)");
    return std::nullopt;
  }
  if (!mps && !kn && required) m.problem("give exactly one of speed_mps, speed_kn");
  return std::nullopt;
}

void read_seed(YamlMap& m, std::uint64_t& seed) {
  const YAML::Node* n = m.take("seed");
  if (!n) return;
  std::uint64_t v = 0;
  if (!is_plain_scalar(*n) || parse_uint64(n->Scalar(), v) != NumberText::ok)
    m.error("seed", "must be a non-negative integer (at most 18446744073709551615)");
  else
    seed = v;
}

void read_start(YamlMap& m, StartPose& s) {
  m("north_m", s.north_m, Rule::range(-kMaxStartCoordinate_m, kMaxStartCoordinate_m));
  m("east_m", s.east_m, Rule::range(-kMaxStartCoordinate_m, kMaxStartCoordinate_m));
  read_deg(m, "heading_deg", s.heading_rad);
  if (std::abs(s.heading_rad) >= kTwoPi) s.heading_rad = wrap_2pi(s.heading_rad);  // any finite angle; 1e100 deg too
  m("surge_mps", s.surge_mps, Rule::range(-kMaxStartSurge_mps, kMaxStartSurge_mps));
}

void read_gusts(YamlMap& m, GustParams& g) {
  m("gust_intensity", g.gust_intensity, Rule::range(0.0, 1.0));
  m("gust_time_constant_s", g.gust_time_constant_s, Rule::range(kMinGustTimeConstant_s, kMaxGustTimeConstant_s));
  if (m("gust_cell_m", g.gust_cell_m) && !gust_cell_allowed(g.gust_cell_m))
    m.error("gust_cell_m", kGustCellRule);
  read_deg(m, "shift_std_deg", g.shift_std_rad, Rule::range(0.0, 90.0));
  m("shift_time_constant_s", g.shift_time_constant_s, Rule::range(kMinShiftTimeConstant_s, kMaxGustTimeConstant_s));
}

// A record path: absolute; relative to the scenario's directory; or, when
// not found there, relative to the repository (data/...).
std::string resolve_record_path(const std::string& file, const std::string& scenario_file) {
  namespace fs = std::filesystem;
  const fs::path p(file);
  if (p.is_absolute()) return p.lexically_normal().string();
  const fs::path local = fs::path(scenario_file).parent_path() / p;
  std::error_code ec;
  if (fs::is_regular_file(local, ec)) return local.lexically_normal().string();
  const fs::path repo = fs::path(brisa_data_dir()).parent_path() / p;
  if (fs::is_regular_file(repo, ec)) return repo.lexically_normal().string();
  return local.lexically_normal().string();
}

void read_record(YamlMap& m, ScenarioWind& w, const std::string& scenario_file) {
  if (!m.require("file", w.file)) return;
  m("loop", w.loop);
  w.file_path = resolve_record_path(w.file, scenario_file);
  try {
    w.series = std::make_shared<const WindSeries>(load_wind_csv(w.file_path, w.loop));
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics()) m.error("file", "wind record: " + d.to_string());
  }
}

void read_wind(YamlMap& m, ScenarioWind& w, const std::string& scenario_file) {
  const Words models = {"constant", "gusty", "timeseries", "guanabara"};
  const int model = read_choice(m, "model", models, 0);
  if (model < 0) return m.skip_rest();
  w.model = static_cast<WindModel>(model);
  m("reference_height_m", w.reference_height_m, Rule::range(kMinReferenceHeight_m, kMaxReferenceHeight_m));
  m("shear_exponent", w.shear_exponent, Rule::range(0.0, 0.5));
  if (w.model == WindModel::constant || w.model == WindModel::gusty) {
    if (const auto v = read_speed(m, true)) w.speed_mps = *v;
    double from = 0.0;
    if (m.require("from_deg", from)) w.from_rad = deg2rad(from);
    if (w.model == WindModel::gusty) read_gusts(m, w.gusts);
    return m.reject_rest("not a key of wind.model " + word_at(models, model));
  }
  if (w.model == WindModel::timeseries) {  // a record; gusts only where given
    w.gusts.gust_intensity = 0.0;
    w.gusts.shift_std_rad = 0.0;
    read_gusts(m, w.gusts);
    read_record(m, w, scenario_file);
    return m.reject_rest("not a key of wind.model timeseries (speed and direction come from the file)");
  }
  const int station = read_choice(m, "station", {"sbrj", "sbgl"}, 0);
  if (station >= 0) w.station = station == 0 ? GuanabaraStation::sbrj : GuanabaraStation::sbgl;
  m("start_hour", w.start_hour, Rule::range(0.0, 24.0));
  const GuanabaraGusts g = guanabara_gusts(w.station);
  w.gusts = GustParams{g.gust_intensity, g.gust_time_constant_s, 0.0, g.shift_std_rad, g.shift_time_constant_s};
  read_gusts(m, w.gusts);
  w.series = std::make_shared<const WindSeries>(guanabara_series(w.station));
  m.reject_rest("not a key of wind.model guanabara (speed and direction come from the preset)");
}

void read_waves(YamlMap& m, ScenarioWaves& w) {
  const int model = read_choice(m, "model", {"none", "gerstner"}, 0);
  if (model < 0) return m.skip_rest();
  if (model == 0) return m.reject_rest("used only with waves.model: gerstner");
  w.enabled = true;
  m("from_wind", w.from_wind);
  WaveSpectrumParams& p = w.spectrum;
  if (w.from_wind) {
    double fetch_km = 0.0;
    if (m("fetch_km", fetch_km, Rule::range(0.0, kMaxFetch_km))) w.fetch_m = 1000.0 * fetch_km;  // 0: fully developed
    m("response_time_s", w.response_time_s, Rule::positive());
    for (const char* k : {"significant_height_m", "peak_period_s", "from_deg", "spectrum"})
      if (m.take(k)) m.error(k, "set by the wind with waves.from_wind: true");
  } else {
    for (const char* k : {"fetch_km", "response_time_s"})
      if (m.take(k)) m.error(k, "used only with waves.from_wind: true");
    m.require("significant_height_m", p.significant_height_m, Rule::range(0.0, kMaxWaveHeight_m));
    m.require("peak_period_s", p.peak_period_s, Rule::range(kMinPeakPeriod_s, kMaxPeakPeriod_s));
    m.require("from_deg", p.from_deg);
    const int spectrum = read_choice(m, "spectrum", {"jonswap", "pierson_moskowitz"}, 0);
    if (spectrum >= 0) p.spectrum = spectrum == 0 ? WaveSpectrum::jonswap : WaveSpectrum::pierson_moskowitz;
  }
  m("components", p.components, Rule::range(1, 64));
  m("spread_deg", p.spread_deg, Rule::range(0.0, 90.0));
  m("gamma", p.gamma, Rule::range(1.0, 10.0));
  m("steepness", p.steepness, Rule::range(0.0, 1.0));
}

void read_current(YamlMap& m, ScenarioCurrent& c) {
  m("speed_mps", c.speed_mps, Rule::range(0.0, kMaxCurrentSpeed_mps));
  read_deg(m, "to_deg", c.to_rad);
  m.map("tidal", [&](YamlMap& t) {
    t.require("amplitude_mps", c.tidal_amplitude_mps, Rule::range(0.0, kMaxCurrentSpeed_mps));
    double hours = 0.0;
    if (t.has("period_h") && t.has("period_s")) t.problem("give only one of period_h, period_s");
    if (t("period_h", hours, Rule::positive())) c.tidal_period_s = 3600.0 * hours;
    t("period_s", c.tidal_period_s, Rule::positive());
    read_deg(t, "phase_deg", c.tidal_phase_rad);
    read_deg(t, "to_deg", c.tidal_to_rad);
  });
}

// A list of [north_m, east_m] pairs at `key` (at least `min` of them; with
// min 0 an absent or null value is an empty list). False on a problem.
bool read_points(YamlMap& m, std::string_view key, std::vector<Vec2>& out, std::size_t min) {
  const YAML::Node* pts = m.take(key);
  if (!pts) return false;
  if (min == 0 && pts->IsNull()) return true;
  if (!pts->IsSequence() || pts->size() < min) {
    m.error(key, min == 0 ? std::string("must be a list of [north_m, east_m] pairs")
                          : "must be a list of at least " + std::to_string(min) + " [north_m, east_m] pairs");
    return false;
  }
  std::size_t i = 0;
  bool ok = true;
  for (const auto& item : *pts) {
    double ne[2] = {0.0, 0.0};
    const std::string path = m.path(key) + "[" + std::to_string(i++) + "]";
    if (read_numbers(m.diagnostics(), item, path, node_line(item, m.line(key)), ne, 2))
      out.emplace_back(ne[0], ne[1]);
    else
      ok = false;
  }
  return ok;
}

void read_waypoints(YamlMap& m, WaypointList& w) {
  m("tolerance_m", w.tolerance_m, Rule::positive());
  m("leg_budget_s", w.leg_budget_s, Rule::nonnegative());
  std::vector<Vec2> points;
  read_points(m, "points", points, 0);
  for (const Vec2& p : points) w.points.emplace_back(p.x(), p.y());
}

void read_motion(YamlMap& m, Motion& motion) {
  const bool velocity = m.has("velocity_ne_mps"), path = m.has("path_ne_m");
  if (velocity == path) {
    m.problem("give velocity_ne_mps: [north, east] or path_ne_m: [[n, e], ...] (with speed_mps)");
    return m.skip_rest();
  }
  if (velocity) {
    double v[2] = {0.0, 0.0};
    if (const YAML::Node* n = m.take("velocity_ne_mps"))
      if (read_numbers(m.diagnostics(), *n, m.path("velocity_ne_mps"), m.line("velocity_ne_mps"), v, 2))
        motion = ConstantVelocity{Vec2(v[0], v[1])};
    return;
  }
  WaypointPath p;
  read_points(m, "path_ne_m", p.points, 2);
  m.require("speed_mps", p.speed_mps, Rule::positive());
  m("loop", p.loop);
  motion = p;
}

void read_obstacle(YamlMap& m, std::vector<Obstacle>& out) {
  const std::size_t problems_before = m.diagnostics().size();
  Obstacle o;
  const Words types = {"buoy", "box", "island"};
  const int type = read_choice(m, "type", types, -2);
  if (type == -2) m.problem("missing key 'type' (buoy, box or island)");
  if (type < 0) return m.skip_rest();
  m("name", o.name);
  if (type == 2) {
    Polygon poly;
    read_points(m, "polygon", poly.vertices, 3);
    if (!m.has("polygon")) m.problem("an island needs polygon: [[north_m, east_m], ...]");
    o.shape = poly;
  } else {
    m.require("north_m", o.pose.north_m);
    m.require("east_m", o.pose.east_m);
    if (type == 0) {
      Circle c;
      m("radius_m", c.radius_m, Rule::positive());
      o.shape = c;
    } else {
      Box b;
      double length = 2.0 * b.half_length_m, width = 2.0 * b.half_width_m;
      m("length_m", length, Rule::positive());
      m("width_m", width, Rule::positive());
      b.half_length_m = 0.5 * length, b.half_width_m = 0.5 * width;
      read_deg(m, "heading_deg", o.pose.heading_rad);
      o.shape = b;
    }
  }
  if (type == 2 && m.has("motion")) {
    m.error("motion", "an island does not move (its polygon is in world coordinates)");
    m.take("motion");
  } else {
    m.map("motion", [&](YamlMap& x) { read_motion(x, o.motion); });
  }
  const std::string problem = obstacle_problem(o);  // only for an obstacle whose keys all read
  if (m.diagnostics().size() == problems_before && !problem.empty()) m.problem(problem);
  out.push_back(std::move(o));
}

void read_command(YamlMap& m, std::vector<ScriptedCommand>& cmds) {
  ScriptedCommand c;
  if (m.require("t_s", c.t_s, Rule::nonnegative()) && !cmds.empty() && c.t_s < cmds.back().t_s)
    m.error("t_s", "must be >= the t_s of the command before (" + format_number(cmds.back().t_s) + ")");
  double rad = 0.0;
  if (read_deg(m, "rudder_deg", rad, Rule::range(-60.0, 60.0))) c.rudder_rad = rad;
  if (read_deg(m, "heading_deg", rad)) c.heading_rad = wrap_pi(rad);
  if (c.rudder_rad && c.heading_rad) m.error("heading_deg", "give rudder_deg or heading_deg, not both");
  if (read_deg(m, "sheet_deg", rad, Rule::range(0.0, 90.0))) c.sheet_rad = rad;
  int level = 0;
  if (m("propeller", level, Rule::range(-5, 5))) c.propeller = level;
  cmds.push_back(c);
}

void read_controller(YamlMap& m, ScenarioController& c) {
  const Words types = {"scripted", "pid", "policy"};
  const int type = read_choice(m, "type", types, 0);
  if (type < 0) return m.skip_rest();
  if (type == 2) {
    m.error("type", "controller '" + word_at(types, type) + "' is not supported yet (agents issue)");
    return m.skip_rest();
  }
  if (type == 1) {  // the sailing PID (agents), steering at the scenario's waypoints
    c.type = ControllerType::pid;
    for (const char* k : {"commands", "autopilot"})
      if (m.take(k)) m.error(k, "used only with controller.type: scripted");
    if (m.has("period_s") && m("period_s", c.period_s, Rule::positive()) && c.period_s > 60.0)
      m.error("period_s", "must be in (0, 60]");
    m("propeller", c.propeller);
    return;
  }
  c.type = ControllerType::scripted;
  for (const char* k : {"period_s", "propeller"})
    if (m.take(k)) m.error(k, "used only with controller.type: pid");
  m.list("commands", [&](YamlMap& item, std::size_t) { read_command(item, c.commands); });
  m.map("autopilot", [&](YamlMap& a) {
    a("heading_gain", c.autopilot.heading_gain, Rule::nonnegative());
    a("rate_gain_s", c.autopilot.rate_gain_s, Rule::nonnegative());
  });
}

void read_event(YamlMap& m, std::vector<WeatherEvent>& events) {
  WeatherEvent e;
  m.require("t_s", e.t_s, Rule::nonnegative());
  m.map("wind", [&](YamlMap& w) {
    if (!w.has("speed_kn") && !w.has("speed_mps") && !w.has("from_deg"))
      w.problem("an event's wind needs speed_kn, speed_mps and/or from_deg");
    e.wind_speed_mps = read_speed(w, false);
    double rad = 0.0;
    if (read_deg(w, "from_deg", rad)) e.wind_from_rad = rad;
  });
  m.map("current", [&](YamlMap& c) {
    if (!c.has("speed_mps") && !c.has("to_deg")) c.problem("an event's current needs speed_mps and/or to_deg");
    double v = 0.0, rad = 0.0;
    if (c("speed_mps", v, Rule::range(0.0, kMaxCurrentSpeed_mps))) e.current_speed_mps = v;
    if (read_deg(c, "to_deg", rad)) e.current_to_rad = rad;
  });
  if (!m.has("wind") && !m.has("current")) m.problem("an event needs wind and/or current");
  events.push_back(e);
}

void read_output(YamlMap& m, ScenarioOutput& o) {
  m("log_period_s", o.log_period_s, Rule::positive());
  m("forces", o.forces);
  m("scan", o.scan);
}

// Reads every key; false when the boat reference itself is invalid.
bool read_scenario(YamlMap& m, Scenario& s) {
  if (m.require("version", s.version) && s.version != 1)
    m.error("version", "must be 1 (the only format version)");
  m("name", s.name);
  bool boat_ok = !m.has("boat") || m("boat", s.boat);
  if (boat_ok && s.boat.empty()) {
    m.error("boat", "must not be empty");
    boat_ok = false;
  }
  if (m.require("duration_s", s.duration_s, Rule::positive()) && s.duration_s > kMaxDuration_s)
    m.error("duration_s", "must be <= 1e9 (about 32 years)");
  m("dt_s", s.dt_s, Rule::range(1e-4, 0.1));  // as a task's physics_dt_s (a tinier step never ends)
  read_seed(m, s.seed);
  m.map("origin", [&](YamlMap& o) {
    o("lat_deg", s.origin_lat_deg, Rule::range(-90.0, 90.0));
    o("lon_deg", s.origin_lon_deg, Rule::range(-180.0, 180.0));
  });
  m.map("start", [&](YamlMap& x) { read_start(x, s.start); });
  m.map("wind", [&](YamlMap& x) { read_wind(x, s.wind, s.file); });
  m.map("waves", [&](YamlMap& x) { read_waves(x, s.waves); });
  m.map("current", [&](YamlMap& x) { read_current(x, s.current); });
  m.list("obstacles", [&](YamlMap& x, std::size_t) { read_obstacle(x, s.obstacles); });
  m.map("waypoints", [&](YamlMap& x) { read_waypoints(x, s.waypoints); });
  m.map("controller", [&](YamlMap& x) { read_controller(x, s.controller); });
  m.list("events", [&](YamlMap& x, std::size_t) { read_event(x, s.events); });
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const WeatherEvent& a, const WeatherEvent& b) { return a.t_s < b.t_s; });
  m.map("output", [&](YamlMap& x) { read_output(x, s.output); });
  const bool recorded = s.wind.model == WindModel::timeseries || s.wind.model == WindModel::guanabara;
  for (const WeatherEvent& e : s.events)
    if (recorded && (e.wind_speed_mps || e.wind_from_rad)) {
      m.error("events", "wind events need wind.model constant or gusty (a record sets the wind)");
      break;
    }
  if (s.controller.type == ControllerType::pid && s.waypoints.points.empty())
    m.error("controller", "controller pid needs waypoints (waypoints.points)");
  s.waves.spectrum.seed = derive_seed(s.seed, kWaveSeedStream);
  return boat_ok;
}

// Resolves the boat reference against the scenario's directory; it must exist.
void resolve_boat(YamlMap& m, Scenario& s) {
  const std::string dir = std::filesystem::path(s.file).parent_path().string();
  s.boat_file = resolve_boat_path(s.boat, dir);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.boat_file, ec))
    m.diagnostics().add(m.has("boat") ? m.line("boat") : 0, "boat", s.boat, "file not found: " + s.boat_file);
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name) {
  YamlDiagnostics d(file_name);
  Scenario s;
  s.file = file_name;
  YAML::Node root;
  if (parse_yaml(yaml_text, d, root) && check_root_map(root, d)) {
    try {
      YamlMap m(d, root, "", 1, /*required=*/false);
      if (read_scenario(m, s)) resolve_boat(m, s);
      m.finish();
    } catch (const YAML::Exception& e) {
      d.add(0, "", "", std::string("invalid YAML: ") + e.what());
    }
  }
  d.throw_if_any();
  return s;
}

Scenario load_scenario(const std::string& path) {
  YamlDiagnostics d(path);
  std::string text;
  if (!read_text_file(path, text, d)) d.throw_if_any();
  return parse_scenario(text, path);
}

}  // namespace brisa
