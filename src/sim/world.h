// World: the environment one boat sails in (wind, current, waves). Mutable
// between steps (weather events, runtime changes); read-only inside a step.
#pragma once

#include "sim/fields/waves.h"
#include "sim/fields/wind.h"

namespace brisa {

struct World {
  WindField wind;
  CurrentField current;
  WaveField waves;  ///< n = 0: calm water
};

}  // namespace brisa
