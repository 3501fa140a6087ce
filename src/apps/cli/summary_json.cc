#include "apps/cli/summary_json.h"

#include "core/units.h"
#include "sim/io/trajectory_csv.h"

namespace brisa::cli {

nlohmann::ordered_json sample_json(const TrajectorySample& s) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  const auto values = contract_values(s);
  for (std::size_t i = 0; i < values.size(); ++i) j[kTrajectoryColumns[i]] = values[i];
  j["propeller"] = s.propeller;  // an integer level
  return j;
}

nlohmann::ordered_json summary_json(const Scenario& s, const RunStats& st) {
  nlohmann::ordered_json j;
  j["brisa_version"] = BRISA_VERSION;
  j["scenario"] = s.file;
  j["name"] = s.name;
  j["boat_file"] = s.boat_file;
  j["seed"] = s.seed;
  j["duration_s"] = st.simulated_s;  // simulated (less than requested if diverged)
  j["requested_duration_s"] = s.duration_s;
  j["dt_s"] = s.dt_s;
  j["steps"] = st.steps;
  j["distance_m"] = st.distance_m;
  j["mean_sog_mps"] = st.simulated_s > 0.0 ? st.distance_m / st.simulated_s : 0.0;
  j["max_abs_roll_deg"] = rad2deg(st.max_abs_roll_rad);
  j["waypoints_reached"] = st.waypoints_reached;
  j["waypoints_total"] = s.waypoints.points.size();
  j["collided"] = st.collided;
  if (st.collided) {
    const Obstacle& o = s.obstacles[static_cast<std::size_t>(st.collision_obstacle)];
    j["collision"] = {{"t_s", st.collided_at_s},
                      {"obstacle_index", st.collision_obstacle},
                      {"obstacle_name", o.name},
                      {"north_m", st.collision_point_ne.x()},
                      {"east_m", st.collision_point_ne.y()}};
  }
  j["diverged"] = st.diverged;
  j["diverged_at_s"] = st.diverged ? nlohmann::ordered_json(st.diverged_at_s) : nlohmann::ordered_json();
  j["final"] = sample_json(st.final);
  j["trajectory_rows"] = st.rows;
  j["log_period_s"] = s.output.log_period_s;
  j["wall_time_s"] = st.wall_s;
  j["real_time_factor"] = st.wall_s > 0.0 ? st.simulated_s / st.wall_s : 0.0;
  return j;
}

}  // namespace brisa::cli
