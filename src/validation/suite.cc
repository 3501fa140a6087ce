#include "validation/experiments.h"

namespace brisa::validation {

std::vector<Experiment> run_suite(const Context& c) {
  return {acceleration(c), turning(c), turn_full_speed(c), tack(c), heel(c), surge_vs_aws(c), polar(c),
          coast_down(c), stability(c)};
}

}  // namespace brisa::validation
