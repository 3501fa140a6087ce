#include "sim/actuators/actuators.h"

#include <algorithm>
#include <cmath>

namespace brisa {

namespace {

// A non-finite command holds the actuator where it is (a servo ignoring a
// corrupt set point); clamp() would pass the NaN on into the state.
double held_or_clamped(double command, double position, double lo, double hi) {
  return std::isfinite(command) ? std::clamp(command, lo, hi) : position;
}

}  // namespace

ActuatorMotion rudder_motion(const BoatModel& m, double rudder_rad, double command_rad) {
  return {rudder_rad, held_or_clamped(command_rad, rudder_rad, -m.rudder_max_rad, m.rudder_max_rad),
          m.rudder_rate_radps};
}

double rudder_servo(const BoatModel& m, double rudder_rad, double command_rad, double dt) {
  return rudder_motion(m, rudder_rad, command_rad).at(dt);
}

ActuatorMotion sheet_motion(const BoatModel& m, double limit_rad, double command_rad) {
  return {limit_rad, held_or_clamped(command_rad, limit_rad, 0.0, m.boom_max_rad), m.sheet_rate_radps};
}

double sheet_winch(const BoatModel& m, double limit_rad, double command_rad, double dt) {
  return sheet_motion(m, limit_rad, command_rad).at(dt);
}

int propeller_level(const BoatModel& m, int command) {
  return std::clamp(command, -m.propeller_max_level, m.propeller_max_level);
}

void hold_boom_in_sheet(BoatState& s, double limit_rate_radps) {
  const double lim = s.sheet_limit_rad;
  if (s.boom_rad > lim) {
    s.boom_rad = lim;
    s.boom_rate_radps = std::min(s.boom_rate_radps, limit_rate_radps);
  } else if (s.boom_rad < -lim) {
    s.boom_rad = -lim;
    s.boom_rate_radps = std::max(s.boom_rate_radps, -limit_rate_radps);
  }
}

}  // namespace brisa
