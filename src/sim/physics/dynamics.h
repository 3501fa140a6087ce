// The forward stage: every force of paper Eq. 1 for one state, and the
// accelerations from (M_RB + M_A) nu_dot = tau (Fossen 2021, Ch. 6,
// mass matrix on the left side).
#pragma once

#include <array>

#include "core/fast_trig.h"
#include "sim/fields/waves.h"
#include "sim/model/boat_model.h"
#include "sim/state.h"
#include "sim/step_data.h"
#include "sim/world.h"

namespace brisa {

/// Per-step constants and environment terms that are costly and smooth over
/// one step, evaluated at the step start and expanded to first order inside
/// it: the water surface at the strips (zeta(p, t) ~ zeta0 + grad zeta
/// (p - p0) + zeta_t (t - t0)), the water velocity at the underwater foils
/// (current + orbital velocity u0 + du/dt (t - t0), the rate along the foil's
/// path at its step-start velocity), the wind (V_ref + dV_ref/dt (t - t0),
/// the rate from the weather), and the wind-shear factor at the
/// sail's centre of effort (f(h) ~ f(h0) (1 + alpha (h - h0) / h0)). At the
/// state it was prepared for, every expansion is exact. Strips and foils are
/// laid out in lanes of four (Double4) for the force evaluation.
struct StepCache {
  /// Four hull strips: body position, 1 for a strip (0 for padding), and
  /// the surface jet at the step start (zero in calm water).
  struct StripBlock {
    Double4 x, y, z, on;
    Double4 p0n, p0e;  ///< horizontal NED position at the step start [m]
    Double4 zeta, dzeta_dn, dzeta_de, dzeta_dt;
  };
  bool surface = false;  ///< waves present
  double t0 = 0.0;
  /// Roll, pitch, yaw and boom angle at the step start, with their sines and
  /// cosines: the stages take theirs by angle addition (near_angles()).
  Double4 angle0{}, sin0{}, cos0{};
  int strip_blocks = 0;
  std::array<StripBlock, BoatModel::kMaxStrips / 4> strips;  ///< the first strip_blocks are set
  double shear_h0 = 1.0, shear_f0 = 1.0;
  double shear_slope = 0.0;  ///< f(h0) alpha / h0 [1/m]
  /// Fluid velocity (NED) per foil lane: wind at the reference height (sail),
  /// current + orbital velocity at the rudder and at the keel, current.
  Double4 fluid_n{}, fluid_e{}, fluid_d{};
  Double4 fluid_rate_n{}, fluid_rate_e{}, fluid_rate_d{};  ///< d/dt of the above (wind, orbital) [m/s^2]
  bool current = false;  ///< a current (else nu_r = nu and nu_c_dot = 0)
  /// Foil lanes (sail, rudder, keel, idle): 0.5 rho A (0: idle), chord, centre
  /// of pressure; the sail's chord and x, y follow the boom (set per stage).
  Double4 foil_k{}, chord_x{}, chord_y{}, cp_x{}, cp_y{}, cp_z{};
  Vec6 propeller = Vec6::Zero();  ///< thrust wrench (the level is fixed over a step)
  double strip_force_scale = 0.0;  ///< rho g (L/N) R^2 [N]
  double inv_strip_radius = 0.0, inv_boom_inertia = 0.0;
  double windage_shear = 1.0;      ///< wind profile factor at the centre of windage
};

/// Points the rudder's chord (foil lane 1) at the rudder angle whose cosine
/// and sine are given (+ = trailing edge to starboard).
inline void set_rudder_chord(StepCache& c, double cos_rudder, double sin_rudder) {
  c.chord_x[1] = -cos_rudder;
  c.chord_y[1] = sin_rudder;
}

/// Fills the cache for state s. The surface at the strips is solved from the
/// track's warm start and written back to it (surface_jets_tracked); without
/// a track, from a cold start.
void prepare_step_cache(const BoatModel& m, const World& w, const BoatState& s, StepCache& c,
                        SurfaceTrack* track = nullptr);

/// Computes all forces and the state derivative at state s with the cache
/// of the current step.
void forward(const BoatModel& m, const World& w, const BoatState& s, const StepCache& cache,
             StepData& d);

/// The state derivative only, for the inner RK4 stages: the same equations as
/// forward() without keeping the force terms (equal to rounding).
struct StateDerivative {
  Vec6 eta_dot, nu_dot;
  double boom_accel;
};
void derivative(const BoatModel& m, const World& w, const BoatState& s, const StepCache& cache,
                StateDerivative& out);

/// Same as forward(cache), exact at s (prepares a cache for s itself): logging and tests.
void forward(const BoatModel& m, const World& w, const BoatState& s, StepData& d);

}  // namespace brisa
