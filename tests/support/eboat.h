// Shared test helpers: the E-Boat model (loaded once) and short runs.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/units.h"
#include "sim/io/boat_yaml.h"
#include "sim/simulator.h"

namespace brisa::testing {

/// The shipped E-Boat, loaded and compiled once per test process.
inline const BoatModel& eboat() {
  static const BoatModel m = load_boat(BRISA_DATA_DIR "/boats/eboat.yaml");
  return m;
}

/// The E-Boat with no gravity, water or air and no damping: a free rigid
/// body (with its added mass), for the conservation tests.
inline BoatModel free_body() {
  BoatModel m = eboat();
  m.gravity = 0.0;
  m.rho_g_water = 0.0;
  m.d_lin.setZero();
  m.d_quad.setZero();
  m.sail.half_rho_area = m.rudder.half_rho_area = m.keel.half_rho_area = 0.0;
  m.windage_x = m.windage_y = 0.0;
  m.boom_damping = 0.0;
  return m;
}

/// World with a true wind of `kn` knots blowing from compass `from_deg`.
inline World wind_world(double kn, double from_deg) {
  World w;
  w.wind.set_from(kn2mps(kn), deg2rad(from_deg));
  return w;
}

/// Proportional heading hold on the rudder (positive rudder turns to starboard).
inline double hold_heading(const BoatState& s, double heading_rad, double gain = 1.5) {
  return std::clamp(gain * wrap_pi(heading_rad - s.eta[5]), -deg2rad(60.0), deg2rad(60.0));
}

/// Runs `steps` physics steps from rest at the origin heading north, calling
/// `control(sim, actuation)` before each step.
inline Simulator run(const World& w, int steps, const std::function<void(const Simulator&, Actuation&)>& control,
                     double heading_rad = 0.0) {
  Simulator sim(eboat(), w);
  sim.reset(initial_state(eboat(), {0.0, 0.0, heading_rad, 0.0}, 1));
  Actuation a;
  for (int i = 0; i < steps && !sim.state().diverged; ++i) {
    control(sim, a);
    sim.step(a);
  }
  return sim;
}

}  // namespace brisa::testing
