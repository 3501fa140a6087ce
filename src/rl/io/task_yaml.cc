// Task files: file units (degrees) converted to the SI fields of TaskSpec.
#include "rl/io/task_yaml.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/units.h"
#include "rl/observation.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/scenario.h"
#include "sim/io/yaml_reader.h"
#include "sim/weather/weather.h"

namespace brisa::rl {

namespace {

const Words kActionWords = {"sheet", "rudder", "propeller"};
const Words kObsWords = {"distance", "trajectory_angle", "trajectory_angle_yara", "surge", "aws", "awa",
                         "awa_yara", "sheet", "boom", "rudder", "propeller", "roll",
                         "sector_port_outer", "sector_port", "sector_ahead", "sector_starboard",
                         "sector_starboard_outer"};

bool is_angle(ObsKind k) {
  return k == ObsKind::trajectory_angle || k == ObsKind::trajectory_angle_yara || k == ObsKind::awa ||
         k == ObsKind::awa_yara || k == ObsKind::sheet || k == ObsKind::boom || k == ObsKind::rudder ||
         k == ObsKind::roll;
}

// Index of `word` in `words`, or -1.
int word_index(Words words, const std::string& word) {
  int i = 0;
  for (const auto w : words) {
    if (w == word) return i;
    ++i;
  }
  return -1;
}

// A sampler: a number, {uniform: [lo, hi]} or {choice: [v, ...]}; `scale`
// converts file units (degrees) to SI.
void read_sampler(YamlMap& m, std::string_view key, Sampler& s, double scale, Rule rule) {
  if (!m.has(key)) return;
  const YAML::Node* n = m.take(key);
  if (n->IsScalar()) {
    double v = 0.0;
    if (read_value(m.diagnostics(), *n, m.path(key), m.line(key), v, rule)) {
      s = Sampler{};
      s.value = v * scale;
    }
    return;
  }
  YamlMap c(m.diagnostics(), *n, m.path(key), m.line(key), false);
  std::vector<double> uniform, choice;
  const bool has_u = c.has("uniform"), has_ch = c.has("choice");  // given, whether or not valid
  const bool u = c("uniform", uniform, rule), ch = c("choice", choice, rule);
  c.finish();
  if (has_u == has_ch) return c.problem("give a number, {uniform: [lo, hi]} or {choice: [values]}");
  if (!u && !ch) return;  // the value broke its rule: reported
  Sampler out;
  if (u) {
    if (uniform.size() != 2 || !(uniform[0] <= uniform[1]))
      return c.error("uniform", "must be [lo, hi] with lo <= hi");
    out.kind = Sampler::Kind::uniform;
    out.lo = uniform[0] * scale;
    out.hi = uniform[1] * scale;
  } else {
    if (choice.empty()) return c.error("choice", "must list at least one value");
    out.kind = Sampler::Kind::choice;
    for (double v : choice) out.values.push_back(v * scale);
  }
  s = out;
}

void read_actions(YamlMap& m, TaskSpec& t) {
  const YAML::Node* n = m.take("actions");
  if (!n) return;
  if (!n->IsSequence() || n->size() == 0)
    return m.error("actions", "must be a list of " + join_words(kActionWords, ", "));
  t.actions.clear();
  std::size_t i = 0;
  for (const auto& item : *n) {
    const std::string path = m.path("actions") + "[" + std::to_string(i++) + "]";
    std::string w;
    if (!read_value(m.diagnostics(), item, path, node_line(item, m.line("actions")), w)) continue;
    const int k = word_index(kActionWords, w);
    const auto kind = static_cast<ActionKind>(k);
    if (k < 0)
      m.diagnostics().add(node_line(item, m.line("actions")), path, w,
                          "must be one of " + join_words(kActionWords, ", "));
    else if (std::find(t.actions.begin(), t.actions.end(), kind) != t.actions.end())
      m.diagnostics().add(node_line(item, m.line("actions")), path, w, "listed twice");
    else
      t.actions.push_back(kind);
  }
}

void read_observation(YamlMap& m, std::vector<ObsTerm>& out) {
  ObsTerm t;
  const int k = read_choice(m, "name", kObsWords, -2);
  if (k == -2) m.problem("missing key 'name'");
  if (k < 0) return m.skip_rest();
  t.kind = static_cast<ObsKind>(k);
  double lo = 0.0, hi = 0.0;
  default_range(t.kind, 1.0, lo, hi);
  const double scale = is_angle(t.kind) ? deg2rad(1.0) : 1.0;
  double v = 0.0;
  t.low = m("low", v) ? v * scale : lo;
  if (m("high", v))
    t.high = v * scale;
  else if (t.kind != ObsKind::distance)
    t.high = hi;
  if (t.high && !(*t.high > t.low)) m.error("high", "must be > low");
  out.push_back(t);
}

void read_reset(YamlMap& m, TaskSpec& t) {
  read_sampler(m, "wind_speed_mps", t.wind_speed_mps, 1.0, Rule::range(0.0, kMaxWindSpeed_mps));  // as a scenario's
  read_sampler(m, "wind_from_deg", t.wind_from_rad, deg2rad(1.0), Rule::any());
  read_sampler(m, "heading_deg", t.heading_rad, deg2rad(1.0), Rule::any());
  m("waypoint_distance_m", t.waypoint_distance_m, Rule::positive());
  read_deg(m, "waypoint_bearing_deg", t.waypoint_bearing_rad);
  m("wind_shear_exponent", t.wind_shear_exponent, Rule::range(0.0, 0.5));
}

// `weather:` (docs/tasks.md): samplers drawn at every reset. Read over the
// task's weather, so that an override changes only the keys it names (its
// wind model and sea stay unless it names them).
void read_weather(YamlMap& m, TaskWeather& w) {
  const bool was_gusty = w.enabled && w.gusty;
  w.enabled = true;
  const int model = read_choice(m, "wind_model", {"constant", "gusty"}, -2);
  if (model >= 0) w.gusty = model == 1;
  const double deg = deg2rad(1.0);
  if (w.gusty) {
    if (!was_gusty) {  // defaults as the scenario's gusty model
      w.gust_intensity.value = 0.15, w.gust_time_constant_s.value = 8.0;
      w.shift_std_rad.value = deg2rad(10.0), w.shift_time_constant_s.value = 120.0;
    }
    read_sampler(m, "gust_intensity", w.gust_intensity, 1.0, Rule::range(0.0, 1.0));
    read_sampler(m, "gust_time_constant_s", w.gust_time_constant_s, 1.0,
                 Rule::range(kMinGustTimeConstant_s, kMaxGustTimeConstant_s));
    if (m.has("gust_cell_m")) {  // 0 or in [1, 1e7], every value it can draw (a range may not reach into (0, 1))
      const int line = m.line("gust_cell_m");
      read_sampler(m, "gust_cell_m", w.gust_cell_m, 1.0, Rule::range(0.0, kMaxGustCell_m));
      const Sampler& g = w.gust_cell_m;
      const bool ok = g.kind == Sampler::Kind::constant ? gust_cell_allowed(g.value)
                      : g.kind == Sampler::Kind::uniform
                          ? gust_cell_allowed(g.lo) && gust_cell_allowed(g.hi) && (g.lo > 0.0 || g.hi == 0.0)
                          : std::all_of(g.values.begin(), g.values.end(), gust_cell_allowed);
      if (!ok) m.diagnostics().add(line, m.path("gust_cell_m"), "", std::string(kGustCellRule) + ", every value it draws");
    }
    read_sampler(m, "shift_std_deg", w.shift_std_rad, deg, Rule::range(0.0, 90.0));
    read_sampler(m, "shift_time_constant_s", w.shift_time_constant_s, 1.0,
                 Rule::range(kMinShiftTimeConstant_s, kMaxGustTimeConstant_s));
  } else {
    for (const char* k : {"gust_intensity", "gust_time_constant_s", "gust_cell_m", "shift_std_deg",
                          "shift_time_constant_s"})
      if (m.take(k)) m.error(k, "used only with wind_model: gusty");
  }
  m.map("waves", [&](YamlMap& x) {
    bool from_wind = w.sea == TaskWeather::Sea::from_wind;
    x("from_wind", from_wind);
    x("components", w.wave_components, Rule::range(1, 64));
    if (from_wind) {
      w.sea = TaskWeather::Sea::from_wind;
      read_sampler(x, "fetch_km", w.fetch_m, 1000.0, Rule::range(0.0, kMaxFetch_km));
      for (const char* k : {"significant_height_m", "peak_period_s", "from_deg"})
        if (x.take(k)) x.error(k, "set by the wind with from_wind: true");
      return;
    }
    if (x.take("fetch_km")) x.error("fetch_km", "used only with from_wind: true");
    const bool had_spectrum = w.sea == TaskWeather::Sea::explicit_spectrum;
    w.sea = TaskWeather::Sea::explicit_spectrum;
    if (!had_spectrum && (!x.has("significant_height_m") || !x.has("peak_period_s")))
      x.problem("give significant_height_m and peak_period_s, or from_wind: true");
    read_sampler(x, "significant_height_m", w.significant_height_m, 1.0, Rule::range(0.0, kMaxWaveHeight_m));
    read_sampler(x, "peak_period_s", w.peak_period_s, 1.0, Rule::range(kMinPeakPeriod_s, kMaxPeakPeriod_s));
    read_sampler(x, "from_deg", w.waves_from_rad, deg, Rule::any());
  });
  read_sampler(m, "current_speed_mps", w.current_speed_mps, 1.0, Rule::range(0.0, kMaxCurrentSpeed_mps));
  read_sampler(m, "current_to_deg", w.current_to_rad, deg, Rule::any());
}

// `obstacle:`, read over the task's (an override changes only the keys it names).
void read_obstacle(YamlMap& m, TaskObstacle& o) {
  const bool had_obstacle = o.enabled;
  o.enabled = true;
  m("length_m", o.length_m, Rule::positive());
  m("width_m", o.width_m, Rule::positive());
  if (!had_obstacle && !m.has("ahead_m")) m.problem("missing key 'ahead_m'");
  read_sampler(m, "ahead_m", o.ahead_m, 1.0, Rule::any());
  read_sampler(m, "lateral_m", o.lateral_m, 1.0, Rule::any());
  m("empty_probability", o.empty_probability, Rule::range(0.0, 1.0));
}

void read_reward(YamlMap& m, RewardParams& r) {
  m("success_radius_m", r.success_radius_m, Rule::positive());
  m("dmax_factor", r.dmax_factor, Rule::range(1.0, 10.0));
  m("dmax_margin_m", r.dmax_margin_m, Rule::nonnegative());
  m("progress_propeller_cut", r.progress_propeller_cut, Rule::range(0.0, 1.0));
  m("regress_gain", r.regress_gain, Rule::nonnegative());
  m("regress_propeller_penalty", r.regress_propeller_penalty, Rule::nonnegative());
}

void read_task(YamlMap& m, TaskSpec& t) {
  int version = 1;
  if (m("version", version) && version != 1) m.error("version", "must be 1 (the only format version)");
  m("id", t.id);
  m("description", t.description);
  if (m("boat", t.boat) && t.boat.empty()) m.error("boat", "must not be empty");
  m("control_period_s", t.control_period_s, Rule::range(0.01, 60.0));
  m("physics_dt_s", t.physics_dt_s, Rule::range(1e-4, 0.1));
  m("max_episode_steps", t.max_episode_steps, Rule::range(1, 100000000));
  read_actions(m, t);
  const int mapping = read_choice(m, "propeller_mapping", {"round", "truncate"}, -2);
  if (mapping >= 0) t.propeller_mapping = mapping == 0 ? PropellerMapping::round : PropellerMapping::truncate;
  if (m.has("observations")) {
    std::vector<ObsTerm> obs;
    m.list("observations", [&](YamlMap& item, std::size_t) { read_observation(item, obs); });
    t.observations = obs;
  }
  m.map("reset", [&](YamlMap& x) { read_reset(x, t); });
  m.map("weather", [&](YamlMap& x) { read_weather(x, t.weather); });
  m.map("obstacle", [&](YamlMap& x) { read_obstacle(x, t.obstacle); });
  m.map("laser_collision", [&](YamlMap& x) {
    t.laser_collision.enabled = true;
    x("outer_m", t.laser_collision.outer_m, Rule::nonnegative());
    x("inner_m", t.laser_collision.inner_m, Rule::nonnegative());
  });
  m("lateral_limit_m", t.lateral_limit_m, Rule::nonnegative());
  m("auto_sheet", t.auto_sheet);
  m.map("reward", [&](YamlMap& x) { read_reward(x, t.reward); });
}

// Whole-task rules, checked after the file (and any overrides) are read.
void check_task(YamlDiagnostics& d, TaskSpec& t, const std::string& file) {
  if (t.id.empty()) d.add(d.line_of("id"), "id", "", "missing: every task needs an id");
  if (t.actions.empty()) d.add(d.line_of("actions"), "actions", "", "missing: list at least one action");
  if (t.observations.empty())
    d.add(d.line_of("observations"), "observations", "", "missing: list at least one observation");
  const double n = t.control_period_s / t.physics_dt_s;
  if (std::abs(n - std::round(n)) > 1e-6)
    d.add(d.line_of("control_period_s"), "control_period_s", std::to_string(t.control_period_s),
          "must be a whole multiple of physics_dt_s (" + std::to_string(t.physics_dt_s) + ")");
  const std::string dir = std::filesystem::path(file).parent_path().string();
  t.boat_file = resolve_boat_path(t.boat, dir);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(t.boat_file, ec))
    d.add(d.line_of("boat"), "boat", t.boat, "file not found: " + t.boat_file);
}

TaskSpec parse_into(TaskSpec t, const std::string& text, const std::string& file, const std::string& base_file) {
  YamlDiagnostics d(file);
  YAML::Node root;
  if (parse_yaml(text, d, root) && check_root_map(root, d)) {
    try {
      YamlMap m(d, root, "", 1, /*required=*/false);
      read_task(m, t);
      m.finish();
    } catch (const YAML::Exception& e) {
      d.add(0, "", "", std::string("invalid YAML: ") + e.what());
    }
  }
  if (d.empty()) check_task(d, t, base_file);
  d.throw_if_any();
  return t;
}

}  // namespace

TaskSpec parse_task(const std::string& yaml_text, const std::string& file_name) {
  TaskSpec t;
  t.file = file_name;
  return parse_into(t, yaml_text, file_name, file_name);
}

TaskSpec load_task(const std::string& path) {
  YamlDiagnostics d(path);
  std::string text;
  if (!read_text_file(path, text, d)) d.throw_if_any();
  return parse_task(text, path);
}

TaskSpec apply_task_overrides(const TaskSpec& spec, const std::string& yaml_text, const std::string& source) {
  return parse_into(spec, yaml_text, source, spec.file);
}

std::string task_path(const std::string& id) {
  return (std::filesystem::path(brisa_data_dir()) / "tasks" / (id + ".yaml")).string();
}

std::vector<std::string> task_ids() {
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(brisa_data_dir()) / "tasks", ec))
    if (e.path().extension() == ".yaml") ids.push_back(e.path().stem().string());
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace brisa::rl
