// Speed log: surge through the water, u_r = u - (R^T v_current)_x (the
// relative velocity of Fossen 2021 §10.3), at the body origin, + forward.
#pragma once

#include "core/rng.h"
#include "core/types.h"
#include "sim/model/params.h"
#include "sim/sensors/readings.h"
#include "sim/state.h"
#include "sim/world.h"

namespace brisa {

/// Noise-free surge through the water [m/s].
double surge_through_water(const World& w, const BoatState& s, const Mat3& R);

/// Samples the log: one normal draw. Fills the values only (not the stamp).
void sample_speed_log(const SensorParams& p, const World& w, const BoatState& s, const Mat3& R,
                      Rng& rng, SpeedLogReading& out);

}  // namespace brisa
