// The forward stage: every force of paper Eq. 1 for one state, and the
// accelerations from (M_RB + M_A) nu_dot = tau (Fossen 2021, Eq. 6.3 form,
// mass matrix on the left side).
#pragma once

#include <array>

#include "sim/fields/waves.h"
#include "sim/model/boat_model.h"
#include "sim/state.h"
#include "sim/step_data.h"
#include "sim/world.h"

namespace brisa {

/// Water surface under the hull for one step: surface jets at the strip
/// points and the origin, and orbital velocities at the underwater foils,
/// evaluated once at the step start and expanded to first order inside it
/// (zeta(p, t) ~ zeta0 + grad zeta (p - p0) + zeta_t (t - t0)).
struct SurfaceCache {
  bool valid = false;
  double t0 = 0.0;
  std::array<Vec2, BoatModel::kMaxStrips> p0{};
  std::array<SurfaceJet, BoatModel::kMaxStrips> jet{};
  Vec2 origin_p0 = Vec2::Zero();
  SurfaceJet origin_jet;
  Vec3 orbital_rudder_n = Vec3::Zero();
  Vec3 orbital_keel_n = Vec3::Zero();
};

/// Fills the cache for state s (no-op in calm water).
void prepare_surface(const BoatModel& m, const World& w, const BoatState& s, SurfaceCache& c);

/// Computes all forces and the state derivative at state s. With cache ==
/// nullptr the surface is evaluated exactly (slower; tests, logging).
void forward(const BoatModel& m, const World& w, const BoatState& s, const SurfaceCache* cache,
             StepData& d);

}  // namespace brisa
