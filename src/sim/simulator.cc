#include "sim/simulator.h"

#include <array>

#include "sim/physics/batch_step.h"
#include "sim/physics/dynamics.h"
#include "sim/physics/hydrostatics.h"

namespace brisa {

BoatState initial_state(const BoatModel& m, const StartPose& pose, std::uint64_t seed) {
  const Vec3 eq = hydrostatic_equilibrium(m);
  BoatState s;
  s.eta << pose.north_m, pose.east_m, eq[0], eq[1], eq[2], pose.heading_rad;
  s.nu.setZero();
  s.nu[0] = pose.surge_mps;
  s.rng.reseed(seed);
  return s;
}

Simulator::Simulator(const BoatModel& model, World world, double dt_s)
    : model_(&model), world_(std::move(world)), dt_(dt_s) {}

void Simulator::step_batch(std::span<Simulator* const> sims, std::span<const Actuation* const> commands) {
  std::array<BatchBoat, kBatchLanes> lanes;
  std::size_t n = 0;
  const auto flush = [&](const Simulator& like) {
    if (n > 0) brisa::step_batch(*like.model_, like.dt_, std::span<const BatchBoat>(lanes.data(), n));
    n = 0;
  };
  const Simulator* lead = nullptr;
  for (std::size_t i = 0; i < sims.size(); ++i) {
    Simulator& s = *sims[i];
    if (s.weather_.active()) s.weather_.advance(s.state_.time_s, s.position(), s.world_);
    const BatchBoat boat{&s.world_, commands[i], &s.state_, &s.track_};
    if (lead && (s.model_ != lead->model_ || s.dt_ != lead->dt_)) {
      brisa::step_batch(*s.model_, s.dt_, std::span<const BatchBoat>(&boat, 1));
      continue;
    }
    lead = lead ? lead : &s;
    lanes[n++] = boat;
    if (n == lanes.size()) flush(*lead);
  }
  if (lead) flush(*lead);
}

void Simulator::refresh_data() { forward(*model_, world_, state_, data_); }

}  // namespace brisa
