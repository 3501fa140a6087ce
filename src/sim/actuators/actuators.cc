#include "sim/actuators/actuators.h"

#include <algorithm>

namespace brisa {

double rudder_servo(const BoatModel& m, double rudder_rad, double command_rad, double dt) {
  const double target = std::clamp(command_rad, -m.rudder_max_rad, m.rudder_max_rad);
  return slew(rudder_rad, target, m.rudder_rate_radps * dt);
}

double sheet_winch(const BoatModel& m, double limit_rad, double command_rad, double dt) {
  const double target = std::clamp(command_rad, 0.0, m.boom_max_rad);
  return slew(limit_rad, target, m.sheet_rate_radps * dt);
}

int propeller_level(const BoatModel& m, int command) {
  return std::clamp(command, -m.propeller_max_level, m.propeller_max_level);
}

void apply_actuators(const BoatModel& m, const Actuation& a, double dt, BoatState& s) {
  s.rudder_rad = rudder_servo(m, s.rudder_rad, a.rudder_rad, dt);
  s.sheet_limit_rad = sheet_winch(m, s.sheet_limit_rad, a.sheet_rad, dt);
  s.propeller_level = propeller_level(m, a.propeller);
  hold_boom_in_sheet(s);
}

void hold_boom_in_sheet(BoatState& s) {
  const double lim = s.sheet_limit_rad;
  if (s.boom_rad > lim) {
    s.boom_rad = lim;
    s.boom_rate_radps = std::min(s.boom_rate_radps, 0.0);
  } else if (s.boom_rad < -lim) {
    s.boom_rad = -lim;
    s.boom_rate_radps = std::max(s.boom_rate_radps, 0.0);
  }
}

}  // namespace brisa
