#include "sim/io/trajectory_csv.h"

#include <charconv>
#include <utility>

#include "core/units.h"

namespace brisa {

namespace {

constexpr std::size_t kMaxRowBytes = 1 << 14;  // 100+ columns of at most 17 characters

struct ForceColumn {
  const char* name;
  Vec6 ForceTerms::*term;
};
constexpr ForceColumn kForceColumns[] = {
    {"gravity", &ForceTerms::gravity},
    {"buoyancy", &ForceTerms::buoyancy},
    {"hull_damping", &ForceTerms::hull_damping},
    {"rigid_body_coriolis", &ForceTerms::rigid_body_coriolis},
    {"added_mass_coriolis", &ForceTerms::added_mass_coriolis},
    {"current_inertia", &ForceTerms::current_inertia},
    {"sail", &ForceTerms::sail},
    {"rudder", &ForceTerms::rudder},
    {"keel", &ForceTerms::keel},
    {"propeller", &ForceTerms::propeller},
    {"windage", &ForceTerms::windage},
    {"total", &ForceTerms::total},
};
constexpr const char* kForceAxes[] = {"_X_n", "_Y_n", "_Z_n", "_K_nm", "_M_nm", "_N_nm"};

// Extras after the contract columns (before strips and force terms).
constexpr const char* kExtraColumns[] = {"rudder_cmd_deg", "sheet_cmd_deg", "propeller_cmd",
                                         "waypoints_reached", "collided", "sail_aoa_deg", "rudder_aoa_deg",
                                         "keel_aoa_deg"};

// Latest sensor readings (docs/sensors.md), held between samples.
constexpr const char* kSensorColumns[] = {
    "wind_sensor_aws_mps", "wind_sensor_awa_deg", "gps_lat_deg",      "gps_lon_deg",
    "gps_sog_mps",         "gps_cog_deg",         "imu_roll_deg",     "imu_pitch_deg",
    "imu_heading_deg",     "imu_p_dps",           "imu_q_dps",        "imu_r_dps",
    "imu_fx_mps2",         "imu_fy_mps2",         "imu_fz_mps2",      "speed_log_mps",
    "array_distance_m",    "array_trajectory_angle_deg", "array_surge_mps", "array_aws_mps",
    "array_awa_deg",       "array_boom_deg",      "array_rudder_deg", "array_propeller",
    "array_roll_deg"};

std::array<double, std::size(kSensorColumns)> sensor_values(const SensorReadings& r) {
  const auto& a = r.array.values;
  return {r.wind.aws_mps,
          rad2deg(r.wind.awa_rad),
          r.gps.lat_deg,
          r.gps.lon_deg,
          r.gps.sog_mps,
          compass_out_deg(r.gps.cog_rad),
          rad2deg(r.imu.roll_rad),
          rad2deg(r.imu.pitch_rad),
          compass_out_deg(r.imu.heading_rad),
          rad2deg(r.imu.rate_radps[0]),
          rad2deg(r.imu.rate_radps[1]),
          rad2deg(r.imu.rate_radps[2]),
          r.imu.specific_force_mps2[0],
          r.imu.specific_force_mps2[1],
          r.imu.specific_force_mps2[2],
          r.speed_log.surge_mps,
          a[kArrayDistance],
          rad2deg(a[kArrayTrajectoryAngle]),
          a[kArraySurge],
          a[kArrayAws],
          rad2deg(a[kArrayAwa]),
          rad2deg(a[kArrayBoom]),
          rad2deg(a[kArrayRudder]),
          a[kArrayPropeller],
          rad2deg(a[kArrayRoll])};
}

// The bow ray scanner's sector minima (latest scan), after everything else.
constexpr const char* kScanColumns[] = {"scan_port_outer_m", "scan_port_m", "scan_ahead_m", "scan_starboard_m",
                                        "scan_starboard_outer_m"};
static_assert(std::size(kScanColumns) == kScanSectors);

void append_int(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

std::array<double, kTrajectoryColumns.size()> contract_values(const TrajectorySample& s) {
  return {s.t_s,           s.north_m,        s.east_m,       s.down_m,    s.roll_deg,
          s.pitch_deg,     s.heading_deg,    s.surge_mps,    s.sway_mps,  s.heave_mps,
          s.roll_rate_dps, s.pitch_rate_dps, s.yaw_rate_dps, s.sog_mps,   s.cog_deg,
          s.rudder_deg,    s.sheet_deg,      s.boom_deg,     static_cast<double>(s.propeller),
          s.tws_mps,       s.twd_deg,        s.aws_mps,      s.awa_deg,   s.wave_elevation_m};
}

void append_number(std::string& out, double x) {
  if (x == 0.0) x = 0.0;  // -0 -> 0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 9);
  out.append(buf, r.ptr);
}

TrajectoryCsv::TrajectoryCsv(int n_strips, bool forces) : n_strips_(n_strips), forces_(forces) {
  for (const char* c : kTrajectoryColumns) columns_.emplace_back(c);
  for (const char* c : kExtraColumns) columns_.emplace_back(c);
  for (int i = 0; i < n_strips_; ++i) columns_.push_back("strip" + std::to_string(i) + "_force_n");
  for (const char* c : kSensorColumns) columns_.emplace_back(c);
  if (forces_)
    for (const auto& f : kForceColumns)
      for (const char* axis : kForceAxes) columns_.push_back(std::string(f.name) + axis);
  for (const char* c : kScanColumns) columns_.emplace_back(c);
}

std::string TrajectoryCsv::header() const {
  std::string h;
  for (const auto& c : columns_) {
    if (!h.empty()) h += ',';
    h += c;
  }
  h += '\n';
  return h;
}

void TrajectoryCsv::append_row(const TrajectorySample& s, const StepData& d, std::string& out) const {
  const auto values = contract_values(s);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    if (i == 18)
      append_int(out, s.propeller);  // the integer level column
    else
      append_number(out, values[i]);
  }
  out += ',';
  append_number(out, s.rudder_cmd_deg);
  out += ',';
  append_number(out, s.sheet_cmd_deg);
  out += ',';
  append_int(out, s.propeller_cmd);
  out += ',';
  append_int(out, s.waypoints_reached);
  out += ',';
  append_int(out, s.collided);
  for (const FoilData* f : {&d.sail, &d.rudder, &d.keel}) {
    out += ',';
    append_number(out, rad2deg(f->alpha_rad));
  }
  for (int i = 0; i < n_strips_; ++i) {
    out += ',';
    append_number(out, d.strip_force_n[static_cast<std::size_t>(i)]);
  }
  for (const double v : sensor_values(s.sensors)) {
    out += ',';
    append_number(out, v);
  }
  if (forces_)
    for (const auto& f : kForceColumns)
      for (int a = 0; a < 6; ++a) {
        out += ',';
        append_number(out, (d.tau.*f.term)[a]);
      }
  for (const double v : s.sensors.scan.sectors_m) {
    out += ',';
    append_number(out, v);
  }
  out += '\n';
}

TrajectoryCsvFile::TrajectoryCsvFile(const std::string& path, TrajectoryCsv format)
    : format_(std::move(format)), file_(path, kMaxRowBytes) {
  file_.buffer().append(format_.header());
}

void TrajectoryCsvFile::write(const TrajectorySample& s, const StepData& d) {
  format_.append_row(s, d, file_.buffer());
  file_.write_if_full();
}

}  // namespace brisa
