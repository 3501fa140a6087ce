#include "sim/sensors/speed_log.h"

namespace brisa {

double surge_through_water(const World& w, const BoatState& s, const Mat3& R) {
  return s.nu[0] - R.col(0).dot(w.current.velocity_n);  // body x of the current
}

void sample_speed_log(const SensorParams& p, const World& w, const BoatState& s, const Mat3& R,
                      Rng& rng, SpeedLogReading& out) {
  out.surge_mps = surge_through_water(w, s, R) + p.speed_log_noise_mps * rng.normal();
}

}  // namespace brisa
