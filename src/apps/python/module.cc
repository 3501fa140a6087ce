// The compiled core of the Python package `brisa` (python/brisa/): thin
// bindings of WaypointEnv and VectorEnv over numpy buffers. The Gymnasium
// API (spaces, info dicts, registration) lives in python/brisa/*.py.
// Batched calls release the GIL; results are written by C++ straight into
// freshly allocated numpy arrays (no intermediate copy).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/units.h"
#include "sim/io/boat_yaml.h"
#include "rl/io/task_yaml.h"
#include "rl/registry.h"
#include "rl/throughput.h"
#include "rl/vector_env.h"

namespace py = pybind11;
using namespace brisa::rl;

namespace {

using F32 = py::array_t<float, py::array::c_style | py::array::forcecast>;

// options["obstacles"]: [{"type": "buoy" | "box" | "island", ...}] in the
// scenario file's keys and units (docs/world.md), NED, the start at the origin.
// x as a double, or ValueError "<where>: '<key>' must be a number".
double number_at(const py::handle& x, const std::string& where, const std::string& key) {
  try {
    return x.cast<double>();
  } catch (const py::cast_error&) {
    throw py::value_error(where + ": '" + key + "' must be a number, not " + std::string(py::str(py::repr(x))));
  }
}

// x as a string (a dict key, a type or a name), else ValueError
// "<where>: <what> must be a string, not <repr>".
std::string text_at(const py::handle& x, const std::string& where, const std::string& what) {
  if (!py::isinstance<py::str>(x))
    throw py::value_error(where + ": " + what + " must be a string, not " + std::string(py::str(py::repr(x))));
  return x.cast<std::string>();
}

// A [north, east] pair, else ValueError "<where>: '<key>' <shape>".
brisa::Vec2 pair_from(const py::handle& v, const std::string& where, const std::string& key, const char* shape) {
  if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v) || py::len(v) != 2)
    throw py::value_error(where + ": '" + key + "' " + shape);
  const py::sequence ne = py::reinterpret_borrow<py::sequence>(v);
  return {number_at(ne[0], where, key), number_at(ne[1], where, key)};
}

// [[n, e], ...] of at least `min_points` pairs.
std::vector<brisa::Vec2> points_from(const py::handle& x, const std::string& where, const std::string& key,
                                     std::size_t min_points) {
  if (!py::isinstance<py::sequence>(x) || py::isinstance<py::str>(x))
    throw py::value_error(where + ": '" + key + "' must be a list of [north_m, east_m] pairs");
  std::vector<brisa::Vec2> out;
  for (const py::handle v : x) out.push_back(pair_from(v, where, key, "holds [north_m, east_m] pairs"));
  if (out.size() < min_points)
    throw py::value_error(where + ": '" + key + "' needs at least " + std::to_string(min_points) + " points");
  return out;
}

// An obstacle's "motion": {"velocity_ne_mps": [n, e]} or {"path_ne_m": [[n, e], ...],
// "speed_mps": s, "loop": False}, as in the scenario file.
brisa::Motion motion_from(const py::handle& x, const std::string& where) {
  if (!py::isinstance<py::dict>(x)) throw py::value_error(where + ": 'motion' must be a dict");
  const py::dict m = py::reinterpret_borrow<py::dict>(x);
  const bool velocity = m.contains("velocity_ne_mps"), path = m.contains("path_ne_m");
  if (velocity == path)
    throw py::value_error(where + ": motion: give velocity_ne_mps: [north, east] or path_ne_m: [[n, e], ...] "
                                  "(with speed_mps)");
  const std::vector<std::string> known = velocity ? std::vector<std::string>{"velocity_ne_mps"}
                                                  : std::vector<std::string>{"path_ne_m", "speed_mps", "loop"};
  for (const auto& kv : m) {
    const auto key = text_at(kv.first, where + ": motion", "a key");
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw py::value_error(where + ": motion: unknown key '" + key + "'");
  }
  if (velocity)
    return brisa::ConstantVelocity{pair_from(m["velocity_ne_mps"], where, "velocity_ne_mps", "must be [north, east] [m/s]")};
  if (!m.contains("speed_mps")) throw py::value_error(where + ": motion: missing key 'speed_mps'");
  brisa::WaypointPath p;
  p.points = points_from(m["path_ne_m"], where, "path_ne_m", 2);
  p.speed_mps = number_at(m["speed_mps"], where, "speed_mps");
  if (m.contains("loop")) {
    if (!py::isinstance<py::bool_>(m["loop"])) throw py::value_error(where + ": motion: 'loop' must be True or False");
    p.loop = m["loop"].cast<bool>();
  }
  return p;
}

std::vector<brisa::Obstacle> obstacles_from(const py::handle& list) {
  if (!py::isinstance<py::list>(list) && !py::isinstance<py::tuple>(list))
    throw py::value_error("reset options: obstacles must be a list of dicts");
  std::vector<brisa::Obstacle> out;
  std::size_t i = 0;
  for (const py::handle item : list) {
    const std::string where = "reset options: obstacles[" + std::to_string(i++) + "]";
    if (!py::isinstance<py::dict>(item)) throw py::value_error(where + ": must be a dict with a 'type'");
    const py::dict d = py::reinterpret_borrow<py::dict>(item);
    const auto num = [&](const char* k, double fallback, bool required) {
      if (!d.contains(k)) {
        if (required) throw py::value_error(where + ": missing key '" + k + "'");
        return fallback;
      }
      return number_at(d[k], where, k);
    };
    if (!d.contains("type")) throw py::value_error(where + ": missing key 'type' (buoy, box or island)");
    const auto type = text_at(d["type"], where, "'type'");
    brisa::Obstacle o;
    std::vector<std::string> known = {"type", "name"};
    if (type == "buoy") {
      o.shape = brisa::Circle{num("radius_m", 0.0, true)};
      o.pose = brisa::Pose2{num("north_m", 0.0, true), num("east_m", 0.0, true), 0.0};
      known.insert(known.end(), {"north_m", "east_m", "radius_m"});
    } else if (type == "box") {
      o.shape = brisa::Box{0.5 * num("length_m", 0.0, true), 0.5 * num("width_m", 0.0, true)};
      o.pose = brisa::Pose2{num("north_m", 0.0, true), num("east_m", 0.0, true),
                            brisa::deg2rad(num("heading_deg", 0.0, false))};
      known.insert(known.end(), {"north_m", "east_m", "length_m", "width_m", "heading_deg"});
    } else if (type == "island") {
      if (!d.contains("polygon")) throw py::value_error(where + ": missing key 'polygon' ([[north_m, east_m], ...])");
      if (d.contains("motion"))
        throw py::value_error(where + ": an island does not move (its polygon is in world coordinates)");
      o.shape = brisa::Polygon{points_from(d["polygon"], where, "polygon", 0)};  // obstacle_problem counts them
      known.push_back("polygon");
    } else {
      throw py::value_error(where + ": type '" + type + "' is not one of buoy, box, island");
    }
    if (d.contains("name")) o.name = text_at(d["name"], where, "'name'");
    if (type != "island") known.push_back("motion");
    if (d.contains("motion")) o.motion = motion_from(d["motion"], where);
    for (const auto& kv : d) {
      const auto key = text_at(kv.first, where, "a key");
      if (std::find(known.begin(), known.end(), key) == known.end())
        throw py::value_error(where + ": unknown key '" + key + "' for a " + type);
    }
    if (const std::string problem = brisa::obstacle_problem(o); !problem.empty())
      throw py::value_error(where + ": " + problem);
    out.push_back(std::move(o));
  }
  return out;
}

ResetOptions reset_options(const py::dict& o) {
  ResetOptions r;
  if (o.contains("obstacles")) r.obstacles = obstacles_from(o["obstacles"]);
  const auto get = [&](const char* key, std::optional<double>& out) {
    if (o.contains(key)) out = number_at(o[key], "reset options", key);
  };
  get("wind_speed_mps", r.wind_speed_mps);
  get("wind_from_rad", r.wind_from_rad);
  get("heading_rad", r.heading_rad);
  get("waypoint_distance_m", r.waypoint_distance_m);
  get("waypoint_bearing_rad", r.waypoint_bearing_rad);
  get("obstacle_ahead_m", r.obstacle_ahead_m);
  get("obstacle_lateral_m", r.obstacle_lateral_m);
  for (const auto& item : o) {
    const auto key = text_at(item.first, "reset options", "a key");
    if (key != "wind_speed_mps" && key != "wind_from_rad" && key != "heading_rad" &&
        key != "waypoint_distance_m" && key != "waypoint_bearing_rad" && key != "obstacle_ahead_m" &&
        key != "obstacle_lateral_m" && key != "obstacles")
      throw py::value_error("reset options: unknown key '" + key +
                            "' (known: wind_speed_mps, wind_from_rad, heading_rad, waypoint_distance_m, "
                            "waypoint_bearing_rad, obstacle_ahead_m, obstacle_lateral_m, obstacles)");
  }
  return r;
}

// env.set_weather(**kwargs): SI keys and degrees where named *_deg.
WeatherChange weather_change(const py::dict& o) {
  WeatherChange c;
  const auto get = [&](const char* key, std::optional<double>& out, double scale) {
    if (o.contains(key)) out = number_at(o[key], "set_weather", key) * scale;
  };
  const double deg = brisa::deg2rad(1.0);
  get("wind_speed_mps", c.wind_speed_mps, 1.0);
  get("wind_from_deg", c.wind_from_rad, deg);
  get("current_speed_mps", c.current_speed_mps, 1.0);
  get("current_to_deg", c.current_to_rad, deg);
  get("gust_intensity", c.gust_intensity, 1.0);
  get("gust_time_constant_s", c.gust_time_constant_s, 1.0);
  get("gust_cell_m", c.gust_cell_m, 1.0);
  get("shift_std_deg", c.shift_std_rad, deg);
  get("shift_time_constant_s", c.shift_time_constant_s, 1.0);
  static const char* known[] = {"wind_speed_mps", "wind_from_deg", "current_speed_mps", "current_to_deg",
                                "gust_intensity", "gust_time_constant_s", "gust_cell_m", "shift_std_deg",
                                "shift_time_constant_s"};
  for (const auto& item : o) {
    const auto key = text_at(item.first, "set_weather", "a key");
    if (std::find(std::begin(known), std::end(known), key) == std::end(known))
      throw py::value_error("set_weather: unknown key '" + key +
                            "' (known: wind_speed_mps, wind_from_deg, current_speed_mps, current_to_deg, "
                            "gust_intensity, gust_time_constant_s, gust_cell_m, shift_std_deg, shift_time_constant_s)");
  }
  return c;
}

py::dict weather_dict(const brisa::WeatherNow& w, const brisa::World& world) {
  py::dict d;
  d["mean_wind_speed_mps"] = w.mean_speed_mps;
  d["mean_wind_from_deg"] = brisa::compass_deg(w.mean_from_rad);
  const brisa::Vec3& v = world.wind.velocity_ref_n;
  d["wind_speed_mps"] = v.norm();
  d["wind_from_deg"] = v.norm() > 0.0 ? brisa::compass_deg(std::atan2(-v.y(), -v.x())) : brisa::compass_deg(w.mean_from_rad);
  d["sea_significant_height_m"] = brisa::significant_height(world.waves);
  d["sea_peak_period_s"] = w.sea_tp_s;
  const brisa::Vec3& c = world.current.velocity_n;
  d["current_speed_mps"] = c.norm();
  d["current_to_deg"] = brisa::compass_deg(std::atan2(c.y(), c.x()));
  return d;
}

py::dict info_dict(const EnvInfo& i) {
  py::dict d;
  d["is_success"] = i.is_success;
  d["distance_m"] = i.distance_m;
  d["collided"] = i.collided;
  d["physics_diverged"] = i.physics_diverged;
  d["wind_speed_mps"] = i.wind_speed_mps;
  d["wind_from_rad"] = i.wind_from_rad;
  d["heading0_rad"] = i.heading0_rad;
  if (i.episode_end) {
    py::dict ep;
    ep["r"] = i.episode_return;
    ep["l"] = i.episode_length;
    d["episode"] = ep;
  }
  return d;
}

// Struct-of-arrays view of N infos, for the Python VectorEnv.
py::dict info_arrays(const std::vector<EnvInfo>& infos) {
  const auto n = static_cast<py::ssize_t>(infos.size());
  py::array_t<bool> success(n), collided(n), diverged(n), end(n);
  py::array_t<double> distance(n), ret(n), wind(n), from(n), heading(n);
  py::array_t<std::int32_t> length(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    const EnvInfo& i = infos[static_cast<std::size_t>(k)];
    success.mutable_at(k) = i.is_success;
    collided.mutable_at(k) = i.collided;
    diverged.mutable_at(k) = i.physics_diverged;
    end.mutable_at(k) = i.episode_end;
    distance.mutable_at(k) = i.distance_m;
    ret.mutable_at(k) = i.episode_return;
    length.mutable_at(k) = i.episode_length;
    wind.mutable_at(k) = i.wind_speed_mps;
    from.mutable_at(k) = i.wind_from_rad;
    heading.mutable_at(k) = i.heading0_rad;
  }
  py::dict d;
  d["is_success"] = success;
  d["distance_m"] = distance;
  d["collided"] = collided;
  d["physics_diverged"] = diverged;
  d["wind_speed_mps"] = wind;
  d["wind_from_rad"] = from;
  d["heading0_rad"] = heading;
  d["episode_end"] = end;
  d["episode_return"] = ret;
  d["episode_length"] = length;
  return d;
}

void check_action(const F32& a, py::ssize_t rows, py::ssize_t dim) {
  const bool single = rows < 0;
  const bool ok = single ? (a.ndim() == 1 && a.shape(0) == dim)
                         : (a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == dim);
  if (!ok) {
    std::string got = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) got += (i ? ", " : "") + std::to_string(a.shape(i));
    got += a.ndim() == 1 ? ",)" : ")";
    const std::string want = single ? "(" + std::to_string(dim) + ",)"
                                    : "(" + std::to_string(rows) + ", " + std::to_string(dim) + ")";
    throw py::value_error("action has shape " + got + ", expected " + want + " (float32 in [-1, 1])");
  }
}

std::vector<float> as_vector(const std::vector<float>& v) { return v; }

py::dict task_dict(const TaskSpec& t) {
  py::dict d;
  d["id"] = t.id;
  d["file"] = t.file;
  d["description"] = t.description;
  d["boat_file"] = t.boat_file;
  d["control_period_s"] = t.control_period_s;
  d["physics_dt_s"] = t.physics_dt_s;
  d["max_episode_steps"] = t.max_episode_steps;
  return d;
}

class PyEnv {
 public:
  PyEnv(const std::string& id, const std::string& overrides) : env_(make_env(id, overrides)) {}
  int obs_dim() const { return static_cast<int>(env_->observation_space().dim()); }
  int act_dim() const { return static_cast<int>(env_->action_space().dim()); }
  py::tuple reset(std::optional<std::uint64_t> seed, const py::dict& options) {
    py::array_t<float> obs(obs_dim());
    EnvInfo info;
    ResetOptions o;
    try {
      o = reset_options(options);
    } catch (...) {  // refused: the episode ends, as for a bad value (WaypointEnv::reset)
      env_->end_episode();
      throw;
    }
    env_->reset(seed, o, obs.mutable_data(), info);
    return py::make_tuple(obs, info_dict(info));
  }
  py::tuple step(const F32& action) {
    check_action(action, -1, act_dim());
    py::array_t<float> obs(obs_dim());
    StepResult r;
    env_->step(action.data(), obs.mutable_data(), r);
    return py::make_tuple(obs, r.reward, r.terminated, r.truncated, info_dict(r.info));
  }
  const WaypointEnv& env() const { return *env_; }
  // std::invalid_argument reaches Python as ValueError (pybind11's translation).
  void set_weather(const py::dict& kw) { env_->set_weather(weather_change(kw)); }
  py::dict weather() const { return weather_dict(env_->weather(), env_->simulator().world()); }
  py::object scan() const {
    const brisa::RayScanReading* r = env_->last_scan();
    if (!r) return py::none();
    py::dict d;
    d["t_s"] = r->t_s;
    d["ranges_m"] = py::array_t<double>(static_cast<py::ssize_t>(r->ranges_m.size()), r->ranges_m.data());
    d["obstacle"] = py::array_t<int>(static_cast<py::ssize_t>(r->obstacle.size()), r->obstacle.data());
    d["sectors_m"] = py::array_t<double>(static_cast<py::ssize_t>(r->sectors_m.size()), r->sectors_m.data());
    return d;
  }

 private:
  std::unique_ptr<WaypointEnv> env_;
};

class PyVectorEnv {
 public:
  PyVectorEnv(const std::string& id, const std::string& overrides, int num_envs, int num_threads)
      : v_(load_task_spec(id, overrides), num_envs, num_threads) {}
  const VectorEnv& vec() const { return v_; }
  void set_weather(std::optional<int> index, const py::dict& kw) {
    const WeatherChange c = weather_change(kw);
    check_weather_change(c);  // before any env changes
    const auto lock = hold();
    if (index && (*index < 0 || *index >= v_.num_envs()))
      throw py::index_error("set_weather: env index " + std::to_string(*index) + " outside [0, " +
                            std::to_string(v_.num_envs()) + ")");
    for (int i = 0; i < v_.num_envs(); ++i)
      if (!index || *index == i) v_.mutable_env(i).set_weather(c);
  }
  py::dict weather(int index) const {
    if (index < 0 || index >= v_.num_envs()) throw py::index_error("weather: env index out of range");
    const auto [now, world] = [&] {  // copied under the lock, made into Python after
      const auto lock = hold();
      const WaypointEnv& e = v_.env(index);
      return std::pair(e.weather(), e.simulator().world());
    }();
    return weather_dict(now, world);
  }
  py::tuple reset(std::optional<std::uint64_t> seed, const py::dict& options) {
    ResetOptions o;
    try {
      o = reset_options(options);
    } catch (...) {  // refused: every episode ends, as VectorEnv::reset does for a bad value
      const auto lock = hold();
      v_.end_episodes();
      throw;
    }
    py::array_t<float> obs({v_.num_envs(), v_.obs_dim()});
    float* po = obs.mutable_data();
    std::vector<EnvInfo> infos(static_cast<std::size_t>(v_.num_envs()));
    {
      const auto lock = hold();
      py::gil_scoped_release release;
      v_.reset(seed, po, infos.data(), o);
    }
    return py::make_tuple(obs, info_arrays(infos));  // Python objects made with the lock free
  }
  py::tuple step(const F32& actions) {
    check_action(actions, v_.num_envs(), v_.act_dim());
    const py::ssize_t n = v_.num_envs();
    py::array_t<float> obs({n, static_cast<py::ssize_t>(v_.obs_dim())}), rew(n);
    py::array_t<bool> term(n), trunc(n);
    float *po = obs.mutable_data(), *pr = rew.mutable_data();
    auto* pt = reinterpret_cast<std::uint8_t*>(term.mutable_data());
    auto* pu = reinterpret_cast<std::uint8_t*>(trunc.mutable_data());
    const float* pa = actions.data();
    std::vector<EnvInfo> infos(static_cast<std::size_t>(n));
    {
      const auto lock = hold();
      py::gil_scoped_release release;
      v_.step(pa, po, pr, pt, pu, infos.data());
    }
    return py::make_tuple(obs, rew, term, trunc, info_arrays(infos));  // Python objects made with the lock free
  }

 private:
  // One call at a time on this VectorEnv from any number of Python threads
  // (its pool runs one parallel-for at a time): the lock is waited for
  // without the GIL, so a thread inside step() can take it back, and held
  // while no Python object is made (a finalizer may call this env).
  std::unique_lock<std::mutex> hold() const {
    std::unique_lock<std::mutex> lock(busy_, std::defer_lock);
    py::gil_scoped_release release;
    lock.lock();
    return lock;
  }

  VectorEnv v_;
  mutable std::mutex busy_;
};

}  // namespace

PYBIND11_MODULE(_brisa, m) {
  m.doc() = "Brisa compiled core (use the `brisa` package)";
  static_assert(sizeof(bool) == 1, "numpy bool buffers are written as bytes");
  py::register_exception<brisa::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("__version__") = BRISA_VERSION;
  m.def("task_ids", &task_ids, "Ids of the shipped tasks (data/tasks/*.yaml)");
  m.def("data_dir", &brisa::brisa_data_dir, "Directory of the shipped data");

  py::class_<PyEnv>(m, "Env")
      .def(py::init<const std::string&, const std::string&>(), py::arg("task_id"), py::arg("overrides") = "")
      .def_property_readonly("obs_dim", &PyEnv::obs_dim)
      .def_property_readonly("act_dim", &PyEnv::act_dim)
      .def_property_readonly("obs_low", [](const PyEnv& e) { return as_vector(e.env().observation_space().low); })
      .def_property_readonly("obs_high", [](const PyEnv& e) { return as_vector(e.env().observation_space().high); })
      .def_property_readonly("act_low", [](const PyEnv& e) { return as_vector(e.env().action_space().low); })
      .def_property_readonly("act_high", [](const PyEnv& e) { return as_vector(e.env().action_space().high); })
      .def_property_readonly("task", [](const PyEnv& e) { return task_dict(e.env().task()); })
      .def_property_readonly("steps", [](const PyEnv& e) { return e.env().steps(); })
      .def("reset", &PyEnv::reset, py::arg("seed") = py::none(), py::arg("options") = py::dict())
      .def("step", &PyEnv::step, py::arg("action"))
      .def("set_weather", &PyEnv::set_weather, py::arg("change"))
      .def("weather", &PyEnv::weather)
      .def("scan", &PyEnv::scan);

  py::class_<PyVectorEnv>(m, "VectorEnv")
      .def(py::init<const std::string&, const std::string&, int, int>(), py::arg("task_id"),
           py::arg("overrides"), py::arg("num_envs"), py::arg("num_threads"))
      .def_property_readonly("num_envs", [](const PyVectorEnv& v) { return v.vec().num_envs(); })
      .def_property_readonly("num_threads", [](const PyVectorEnv& v) { return v.vec().num_threads(); })
      .def_property_readonly("obs_dim", [](const PyVectorEnv& v) { return v.vec().obs_dim(); })
      .def_property_readonly("act_dim", [](const PyVectorEnv& v) { return v.vec().act_dim(); })
      .def_property_readonly("task", [](const PyVectorEnv& v) { return task_dict(v.vec().task()); })
      .def("reset", &PyVectorEnv::reset, py::arg("seed") = py::none(), py::arg("options") = py::dict())
      .def("step", &PyVectorEnv::step, py::arg("actions"))
      .def("set_weather", &PyVectorEnv::set_weather, py::arg("index"), py::arg("change"))
      .def("weather", &PyVectorEnv::weather, py::arg("index"));

  m.def("measure_vector_env", [](const std::string& id, int n, int threads, double seconds) {
    const Throughput t = measure_vector_env(id, n, threads, seconds);
    return t.steps_per_s;
  });
}
