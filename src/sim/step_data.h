// StepData: scratch written by every physics evaluation, grouped by the
// stage that fills it, with EACH force term kept separately (ARCHITECTURE.md
// §2) for logs, tests and the viewer. All vectors in the body frame unless
// the name ends in _n (NED).
#pragma once

#include <array>

#include "core/types.h"
#include "sim/model/boat_model.h"

namespace brisa {

/// One foil's flow and force (paper Eqs. 4-5).
struct FoilData {
  Vec3 point = Vec3::Zero();  ///< centre of pressure [m]
  Vec3 flow = Vec3::Zero();   ///< apparent flow at the CoP, section plane [m/s] (where the fluid goes)
  double speed_mps = 0.0;
  double alpha_rad = 0.0;     ///< angle of attack 0..pi between flow and chord
  double cl = 0.0, cd = 0.0;
  Vec3 force = Vec3::Zero();  ///< [N]
};

/// Generalised forces tau = [X Y Z K M N] about the body origin [N, N m].
struct ForceTerms {
  Vec6 gravity = Vec6::Zero();
  Vec6 buoyancy = Vec6::Zero();         ///< strip buoyancy over the (wavy) surface
  Vec6 hull_damping = Vec6::Zero();     ///< -D(nu_r) nu_r
  Vec6 rigid_body_coriolis = Vec6::Zero();  ///< -C_RB(nu) nu
  Vec6 added_mass_coriolis = Vec6::Zero();  ///< -C_A(nu_r) nu_r
  Vec6 current_inertia = Vec6::Zero();  ///< M_A nu_c_dot (rotating frame, steady current)
  Vec6 sail = Vec6::Zero();
  Vec6 rudder = Vec6::Zero();
  Vec6 keel = Vec6::Zero();
  Vec6 propeller = Vec6::Zero();
  Vec6 windage = Vec6::Zero();          ///< air drag of hull and rig
  Vec6 total = Vec6::Zero();
};

struct StepData {
  // kinematics stage
  Mat3 R = Mat3::Identity();  ///< body -> NED
  Mat3 T = Mat3::Identity();  ///< body rates -> Euler rates
  Vec6 nu_r = Vec6::Zero();   ///< velocity relative to the current
  // environment stage
  Vec3 wind_at_ce_n = Vec3::Zero();  ///< true wind at the sail centre of effort (NED)
  double wave_elevation_m = 0.0;     ///< mean surface elevation over the strips (+ up) [m]
  std::array<double, BoatModel::kMaxStrips> strip_axis_depth_m{};  ///< axis below the surface
  std::array<double, BoatModel::kMaxStrips> strip_force_n{};
  // forces stage
  FoilData sail, rudder, keel;
  double boom_moment_aero = 0.0;     ///< sail moment about the mast [N m]
  double boom_moment_gravity = 0.0;
  ForceTerms tau;
  // accelerations stage
  Vec6 eta_dot = Vec6::Zero();
  Vec6 nu_dot = Vec6::Zero();
  double boom_accel = 0.0;
};

}  // namespace brisa
