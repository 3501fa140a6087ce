// The forward stage: every force of paper Eq. 1 for one state, and the
// accelerations from (M_RB + M_A) nu_dot = tau (Fossen 2021, Ch. 6,
// mass matrix on the left side).
#pragma once

#include <array>

#include "sim/fields/waves.h"
#include "sim/model/boat_model.h"
#include "sim/state.h"
#include "sim/step_data.h"
#include "sim/world.h"

namespace brisa {

/// Environment terms that are costly and smooth over one step, evaluated at
/// the step start and expanded to first order inside it: the water surface
/// (zeta(p, t) ~ zeta0 + grad zeta (p - p0) + zeta_t (t - t0)) at the strips
/// and the origin, the orbital velocities at the underwater foils (held),
/// and the wind-shear factor at the sail's centre of effort
/// (f(h) ~ f(h0) (1 + alpha (h - h0) / h0)).
struct StepCache {
  bool valid = false;   ///< surface part filled (waves present)
  double shear_h0 = 1.0, shear_f0 = 1.0;
  double t0 = 0.0;
  std::array<Vec2, BoatModel::kMaxStrips> p0{};
  std::array<SurfaceJet, BoatModel::kMaxStrips> jet{};
  Vec2 origin_p0 = Vec2::Zero();
  SurfaceJet origin_jet;
  Vec3 orbital_rudder_n = Vec3::Zero();
  Vec3 orbital_keel_n = Vec3::Zero();
};

/// Fills the cache for state s.
void prepare_step_cache(const BoatModel& m, const World& w, const BoatState& s, StepCache& c);

/// Computes all forces and the state derivative at state s. With cache ==
/// nullptr the environment is evaluated exactly (slower; tests, logging).
void forward(const BoatModel& m, const World& w, const BoatState& s, const StepCache* cache,
             StepData& d);

}  // namespace brisa
