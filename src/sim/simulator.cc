#include "sim/simulator.h"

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

void Simulator::refresh_data() { forward(*model_, world_, state_, data_); }

}  // namespace brisa
