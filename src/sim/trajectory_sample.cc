#include "sim/trajectory_sample.h"

#include <cmath>

#include "core/units.h"

namespace brisa {

ApparentWind apparent_wind_at_ce(const BoatState& s, const StepData& d) {
  const Vec3 v = s.nu.head<3>();
  const Vec3 omega = s.nu.tail<3>();
  return deck_plane_wind(d.R.transpose() * d.wind_at_ce_n - (v + omega.cross(d.sail.point)));
}

double compass_out_deg(double rad) {
  const double d = compass_deg(rad);
  return d >= 360.0 - 5e-7 ? 0.0 : d;
}

TrajectorySample make_sample(const Simulator& sim, double t_s, const Actuation& command,
                             double twd_fallback_rad, int waypoints_reached) {
  const BoatState& s = sim.state();
  const StepData& d = sim.data();
  TrajectorySample r;
  r.t_s = t_s;
  r.north_m = s.eta[0];
  r.east_m = s.eta[1];
  r.down_m = s.eta[2];
  r.roll_deg = rad2deg(s.eta[3]);
  r.pitch_deg = rad2deg(s.eta[4]);
  r.heading_deg = compass_out_deg(s.eta[5]);
  r.surge_mps = s.nu[0];
  r.sway_mps = s.nu[1];
  r.heave_mps = s.nu[2];
  r.roll_rate_dps = rad2deg(s.nu[3]);
  r.pitch_rate_dps = rad2deg(s.nu[4]);
  r.yaw_rate_dps = rad2deg(s.nu[5]);

  const Vec3 ground_n = d.R * s.nu.head<3>();
  r.sog_mps = std::hypot(ground_n.x(), ground_n.y());
  r.cog_deg = r.sog_mps > 0.0 ? compass_out_deg(std::atan2(ground_n.y(), ground_n.x())) : 0.0;

  r.rudder_deg = rad2deg(s.rudder_rad);
  r.sheet_deg = rad2deg(s.sheet_limit_rad);
  r.boom_deg = rad2deg(s.boom_rad);
  r.propeller = s.propeller_level;

  const Vec3& w = sim.world().wind.velocity_ref_n;
  r.tws_mps = std::hypot(w.x(), w.y());
  r.twd_deg = compass_out_deg(r.tws_mps > 0.0 ? std::atan2(-w.y(), -w.x()) : twd_fallback_rad);
  const ApparentWind aw = apparent_wind_at_ce(s, d);
  r.aws_mps = aw.speed_mps;
  r.awa_deg = rad2deg(aw.angle_rad);
  r.wave_elevation_m = sim.world().waves.n > 0 ? elevation(sim.world().waves, s.eta[0], s.eta[1], s.time_s) : 0.0;

  r.rudder_cmd_deg = rad2deg(command.rudder_rad);
  r.sheet_cmd_deg = rad2deg(command.sheet_rad);
  r.propeller_cmd = command.propeller;
  r.waypoints_reached = waypoints_reached;
  return r;
}

}  // namespace brisa
