// Boat parameters exactly as written in a boat file (data/boats/*.yaml):
// plain structs, file units (the unit is in each key name), and one visit()
// per struct listing every key with its rule. The same visit() drives the
// YAML reader (sim/io/boat_yaml.cc) and the resolved-YAML writer, so a key
// exists in exactly one place. BoatModel (boat_model.h) compiles these into
// SI, precomputed matrices and tables.
//
// Frames: body frame FRD (x forward, y starboard, z down), origin at the
// reference point of the boat file (for the E-Boat: Yara's base_link origin,
// see docs/frames.md). All positions below are in that frame [m].
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/types.h"

namespace brisa {

/// Validation rule attached to a numeric key.
struct Rule {
  enum class Kind { any, positive, nonnegative, range, integer_range } kind = Kind::any;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();

  static constexpr Rule any() { return {}; }
  static constexpr Rule positive() { return {Kind::positive}; }
  static constexpr Rule nonnegative() { return {Kind::nonnegative}; }
  static constexpr Rule range(double lo, double hi) { return {Kind::range, lo, hi}; }
  /// A whole number in [lo, hi] (for numbers kept as doubles, e.g. list items).
  static constexpr Rule integer_range(double lo, double hi) { return {Kind::integer_range, lo, hi}; }
};

/// One rigid part of the boat, lumped into the 6-DOF body.
struct MassElement {
  std::string name;
  double mass_kg = 0.0;
  Vec3 cg_m = Vec3::Zero();  ///< centre of gravity, body frame
  /// Inertia about the element's own CG in body axes: Ixx Iyy Izz Ixy Ixz Iyz [kg m^2]
  /// (products I_xy = int x y dm, Fossen 2021 §3.3; the tensor holds -I_xy).
  std::array<double, 6> inertia_kgm2{};
};
template <class V> void visit(V& v, MassElement& p) {
  v("name", p.name);
  v("mass_kg", p.mass_kg, Rule::positive());
  v("cg_m", p.cg_m);
  v("inertia_kgm2", p.inertia_kgm2);
}

/// Lift / drag coefficients over the angle of attack 0..180 deg.
struct FoilTable {
  std::vector<double> angle_deg;  ///< strictly increasing, from 0 to 180
  std::vector<double> cl;
  std::vector<double> cd;
};
template <class V> void visit(V& v, FoilTable& p) {
  v("angle_deg", p.angle_deg);
  v("cl", p.cl);
  v("cd", p.cd);
}

/// Hull hydrodynamics of Eq. 1: added mass and damping (positive numbers).
struct HullParams {
  /// Diagonal added mass [X_udot Y_vdot Z_wdot K_pdot M_qdot N_rdot] as positive
  /// kg / kg m^2 (M_A = diag of these).
  std::array<double, 6> added_mass{};
  bool added_mass_coriolis = true;             ///< include C_A(nu_r) nu_r
  std::array<double, 6> linear_damping{};      ///< X_u Y_v Z_w K_p M_q N_r [N s/m, N m s]
  std::array<double, 6> quadratic_damping{};   ///< X_|u|u ... [N s^2/m^2, N m s^2]
  double astern_surge_damping_factor = 1.0;    ///< surge damping multiplier when u_r < 0
};
template <class V> void visit(V& v, HullParams& p) {
  v("added_mass", p.added_mass, Rule::nonnegative());
  v("added_mass_coriolis", p.added_mass_coriolis);
  v("linear_damping", p.linear_damping, Rule::nonnegative());
  v("quadratic_damping", p.quadratic_damping, Rule::nonnegative());
  v("astern_surge_damping_factor", p.astern_surge_damping_factor, Rule::positive());
}

/// Strip buoyancy on a 2 x N grid of half-cylinder hull strips (paper Fig. 9).
struct HydrostaticsParams {
  double water_density_kgm3 = 997.0;
  double gravity_mps2 = 9.81;
  int strips_per_side = 2;      ///< N
  double grid_length_m = 2.4;   ///< L; strip length L / N
  double grid_width_m = 0.9;    ///< distance between the two rows
  double strip_radius_m = 0.4;  ///< half-cylinder radius R (max immersion)
  Vec3 grid_center_m = Vec3::Zero();  ///< grid centre; strips lie at its z (keel line)
};
template <class V> void visit(V& v, HydrostaticsParams& p) {
  v("water_density_kgm3", p.water_density_kgm3, Rule::positive());
  v("gravity_mps2", p.gravity_mps2, Rule::positive());
  v("strips_per_side", p.strips_per_side, Rule::range(1, 16));
  v("grid_length_m", p.grid_length_m, Rule::positive());
  v("grid_width_m", p.grid_width_m, Rule::positive());
  v("strip_radius_m", p.strip_radius_m, Rule::positive());
  v("grid_center_m", p.grid_center_m);
}

/// Area, fluid and coefficient table shared by sail, rudder and keel.
struct FoilParams {
  double area_m2 = 0.0;
  double fluid_density_kgm3 = 0.0;
  FoilTable table;
};
template <class V> void visit(V& v, FoilParams& p) {
  v("area_m2", p.area_m2, Rule::positive());
  v("fluid_density_kgm3", p.fluid_density_kgm3, Rule::positive());
  v("table", p.table);
}

/// Main sail on a boom hinged at the mast.
struct SailParams {
  FoilParams foil;
  Vec3 boom_pivot_m = Vec3::Zero();  ///< gooseneck (hinge on the mast axis)
  double ce_along_boom_m = 0.0;      ///< centre of effort: distance aft of the mast along the boom
  double ce_above_boom_m = 0.0;      ///< centre of effort: height above the boom
};
template <class V> void visit(V& v, SailParams& p) {
  v("foil", p.foil);
  v("boom_pivot_m", p.boom_pivot_m);
  v("ce_along_boom_m", p.ce_along_boom_m, Rule::nonnegative());
  v("ce_above_boom_m", p.ce_above_boom_m, Rule::nonnegative());
}

/// Boom hinge dynamics and the sheet (paper Algorithm 1).
struct BoomParams {
  double inertia_kgm2 = 1.0;        ///< boom + sail about the mast axis
  double damping_nms = 0.5;         ///< hinge viscous damping [N m s/rad]
  double mass_kg = 0.0;             ///< boom + sail (for the gravity moment when heeled)
  double cg_along_boom_m = 0.0;     ///< CG distance aft of the mast along the boom
  double max_angle_deg = 90.0;      ///< sheet fully eased
  double sheet_rate_dps = 28.65;    ///< rate of the sheet limit [deg/s]
};
template <class V> void visit(V& v, BoomParams& p) {
  v("inertia_kgm2", p.inertia_kgm2, Rule::positive());
  v("damping_nms", p.damping_nms, Rule::nonnegative());
  v("mass_kg", p.mass_kg, Rule::nonnegative());
  v("cg_along_boom_m", p.cg_along_boom_m, Rule::nonnegative());
  v("max_angle_deg", p.max_angle_deg, Rule::range(0.0, 180.0));
  v("sheet_rate_dps", p.sheet_rate_dps, Rule::positive());
}

/// Rudder: a foil turning about a vertical stock.
struct RudderParams {
  FoilParams foil;
  Vec3 cp_m = Vec3::Zero();        ///< centre of pressure (on the stock axis)
  double max_angle_deg = 60.0;
  double rate_dps = 22.92;         ///< servo slew rate [deg/s]
};
template <class V> void visit(V& v, RudderParams& p) {
  v("foil", p.foil);
  v("cp_m", p.cp_m);
  v("max_angle_deg", p.max_angle_deg, Rule::range(0.0, 90.0));
  v("rate_dps", p.rate_dps, Rule::positive());
}

/// Fixed keel fin.
struct KeelParams {
  FoilParams foil;
  Vec3 cp_m = Vec3::Zero();
};
template <class V> void visit(V& v, KeelParams& p) {
  v("foil", p.foil);
  v("cp_m", p.cp_m);
}

/// Electric propeller with discrete levels -max..max.
struct PropellerParams {
  Vec3 position_m = Vec3::Zero();
  int max_level = 5;
  std::vector<double> thrust_n;  ///< thrust per level, from -max to +max (2 max + 1 values)
};
template <class V> void visit(V& v, PropellerParams& p) {
  v("position_m", p.position_m);
  v("max_level", p.max_level, Rule::range(0, 20));
  v("thrust_n", p.thrust_n);
}

/// Air drag of the hull topsides, mast and rigging ("windage"), per body
/// axis: X = 1/2 rho c A_F |V| V_x, Y = 1/2 rho c A_L |V| V_y in the apparent
/// wind V at the centre of windage (Fossen 2021 §10.1, wind forces with
/// C_X = c cos(gamma), C_Y = c sin(gamma)); air density from the sail foil.
struct WindageParams {
  double frontal_area_m2 = 0.0;   ///< A_F, projected on the body y-z plane
  double lateral_area_m2 = 0.0;   ///< A_L, projected on the body x-z plane
  double drag_coefficient = 0.0;  ///< c
  Vec3 centre_m = Vec3::Zero();   ///< centre of windage
};
template <class V> void visit(V& v, WindageParams& p) {
  v("frontal_area_m2", p.frontal_area_m2, Rule::nonnegative());
  v("lateral_area_m2", p.lateral_area_m2, Rule::nonnegative());
  v("drag_coefficient", p.drag_coefficient, Rule::range(0.0, 3.0));
  v("centre_m", p.centre_m);
}

/// Sensor mounts and noise (docs/sensors.md). Rates in Hz; noise is the
/// standard deviation of zero-mean Gaussian noise, drawn from the state RNG.
struct SensorParams {
  Vec3 wind_sensor_m = Vec3::Zero();  ///< masthead anemometer / vane
  double wind_rate_hz = 10.0;
  double wind_speed_noise_mps = 0.0;
  double wind_angle_noise_deg = 0.0;
  Vec3 gps_antenna_m = Vec3::Zero();
  double gps_rate_hz = 1.0;
  double gps_horizontal_noise_m = 0.0;
  Vec3 imu_m = Vec3::Zero();
  double imu_rate_hz = 50.0;
  double imu_attitude_noise_deg = 0.0;
  double imu_gyro_noise_dps = 0.0;
  double imu_accel_noise_mps2 = 0.0;
  double speed_log_rate_hz = 1.0;
  double speed_log_noise_mps = 0.0;
  double sensor_array_period_s = 2.0;  ///< the paper's sensor-array vector (§4.2.2)
  Vec3 ray_scanner_m = Vec3::Zero();   ///< bow obstacle ray scanner (spec §7, docs/sensors.md)
  double ray_scanner_rate_hz = 40.0;
  double ray_scanner_noise_m = 0.0;    ///< sigma of the range noise
  double ray_scanner_min_range_m = 0.1;
  double ray_scanner_max_range_m = 60.0;  ///< also what a ray that sees nothing reports
};
template <class V> void visit(V& v, SensorParams& p) {
  v("wind_sensor_m", p.wind_sensor_m);
  v("wind_rate_hz", p.wind_rate_hz, Rule::positive());
  v("wind_speed_noise_mps", p.wind_speed_noise_mps, Rule::nonnegative());
  v("wind_angle_noise_deg", p.wind_angle_noise_deg, Rule::nonnegative());
  v("gps_antenna_m", p.gps_antenna_m);
  v("gps_rate_hz", p.gps_rate_hz, Rule::positive());
  v("gps_horizontal_noise_m", p.gps_horizontal_noise_m, Rule::nonnegative());
  v("imu_m", p.imu_m);
  v("imu_rate_hz", p.imu_rate_hz, Rule::positive());
  v("imu_attitude_noise_deg", p.imu_attitude_noise_deg, Rule::nonnegative());
  v("imu_gyro_noise_dps", p.imu_gyro_noise_dps, Rule::nonnegative());
  v("imu_accel_noise_mps2", p.imu_accel_noise_mps2, Rule::nonnegative());
  v("speed_log_rate_hz", p.speed_log_rate_hz, Rule::positive());
  v("speed_log_noise_mps", p.speed_log_noise_mps, Rule::nonnegative());
  v("sensor_array_period_s", p.sensor_array_period_s, Rule::positive());
  v("ray_scanner_m", p.ray_scanner_m);
  v("ray_scanner_rate_hz", p.ray_scanner_rate_hz, Rule::positive());
  v("ray_scanner_noise_m", p.ray_scanner_noise_m, Rule::nonnegative());
  v("ray_scanner_min_range_m", p.ray_scanner_min_range_m, Rule::nonnegative());
  v("ray_scanner_max_range_m", p.ray_scanner_max_range_m, Rule::positive());
}

/// A whole boat file.
struct BoatParams {
  std::string name;
  std::vector<MassElement> mass_elements;
  HullParams hull;
  HydrostaticsParams hydrostatics;
  SailParams sail;
  BoomParams boom;
  RudderParams rudder;
  KeelParams keel;
  PropellerParams propeller;
  WindageParams windage;
  SensorParams sensors;
};
template <class V> void visit(V& v, BoatParams& p) {
  v("name", p.name);
  v("mass_elements", p.mass_elements);
  v("hull", p.hull);
  v("hydrostatics", p.hydrostatics);
  v("sail", p.sail);
  v("boom", p.boom);
  v("rudder", p.rudder);
  v("keel", p.keel);
  v("propeller", p.propeller);
  v("windage", p.windage);
  v("sensors", p.sensors);
}

}  // namespace brisa
