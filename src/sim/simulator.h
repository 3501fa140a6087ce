// Simulator: one boat in one world, stepped at a fixed dt. The API that
// rl/ and the apps use (they never call the physics stages directly).
#pragma once

#include <cstdint>

#include "sim/model/boat_model.h"
#include "sim/physics/step.h"
#include "sim/state.h"
#include "sim/step_data.h"
#include "sim/world.h"

namespace brisa {

/// A state at rest in calm-water hydrostatic equilibrium (draft, heel and
/// trim from the boat file), at the given pose; RNG seeded with seed.
BoatState initial_state(const BoatModel& m, const StartPose& pose, std::uint64_t seed);

class Simulator {
 public:
  Simulator(const BoatModel& model, World world, double dt_s = 0.01);

  void reset(const BoatState& s) { state_ = s; }
  /// Advances one physics step with the given actuator commands.
  void step(const Actuation& a) { brisa::step(*model_, world_, a, dt_, state_, data_); }
  /// Recomputes StepData for the current state (exact surface), e.g. for logging.
  void refresh_data();

  const BoatModel& model() const { return *model_; }
  const BoatState& state() const { return state_; }
  BoatState& mutable_state() { return state_; }
  const StepData& data() const { return data_; }
  const World& world() const { return world_; }
  World& mutable_world() { return world_; }
  double dt() const { return dt_; }

 private:
  const BoatModel* model_;
  World world_;
  double dt_;
  BoatState state_;
  StepData data_;
};

}  // namespace brisa
