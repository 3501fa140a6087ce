// Simulator: one boat in one world, stepped at a fixed dt. The API that
// rl/ and the apps use (they never call the physics stages directly).
#pragma once

#include <cstdint>
#include <span>

#include "sim/model/boat_model.h"
#include "sim/physics/step.h"
#include "sim/state.h"
#include "sim/step_data.h"
#include "sim/weather/weather.h"
#include "sim/world.h"

namespace brisa {

/// A state at rest in calm-water hydrostatic equilibrium (draft, heel and
/// trim from the boat file), at the given pose; RNG seeded with seed.
BoatState initial_state(const BoatModel& m, const StartPose& pose, std::uint64_t seed);

class Simulator {
 public:
  Simulator(const BoatModel& model, World world, double dt_s = 0.01);

  /// Sets the state; an active weather restarts at its time and position.
  void reset(const BoatState& s) {
    state_ = s;
    track_.clear();
    if (weather_.active()) weather_.start(s.time_s, position(), world_);
  }
  /// Advances one physics step with the given actuator commands (the
  /// weather first moves the world to the step's start time).
  void step(const Actuation& a) {
    if (weather_.active()) weather_.advance(state_.time_s, position(), world_);
    brisa::step(*model_, world_, a, dt_, state_, data_, &track_);
  }
  /// Advances several simulators one physics step each, their boats in the
  /// lanes of one batched step (sim/physics/batch_step.h): each as step()
  /// would to rounding, and with the same bits whatever the others are (also
  /// alone). No StepData is kept. sims[i] takes commands[i]; sims that share
  /// no model or dt with the first are stepped alone.
  static void step_batch(std::span<Simulator* const> sims, std::span<const Actuation* const> commands);
  /// Sets the weather and applies it to the world at the state's time.
  void set_weather(const Weather& w) {
    weather_ = w;
    weather_.start(state_.time_s, position(), world_);
  }
  const Weather& weather() const { return weather_; }
  /// For runtime changes (Weather::set_wind etc. with mutable_world()).
  Weather& mutable_weather() { return weather_; }
  Vec2 position() const { return Vec2(state_.eta[0], state_.eta[1]); }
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
  Weather weather_;  ///< inactive by default: the world changes only when set
  double dt_;
  BoatState state_;
  SurfaceTrack track_;  ///< the wave surface at the strips, carried from step to step
  StepData data_;
};

}  // namespace brisa
