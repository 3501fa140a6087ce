// The experiments of `brisa validate` (docs/validation.md), one function
// each; the suite runs them in this order.
#pragma once

#include <vector>

#include "validation/check.h"
#include "validation/runs.h"

namespace brisa::validation {

Experiment acceleration(const Context& c);     // paper Fig. 20
Experiment turning(const Context& c);          // paper Fig. 21
Experiment turn_full_speed(const Context& c);  // paper Fig. 22, ITTC turning circle
Experiment tack(const Context& c);             // paper Fig. 23
Experiment heel(const Context& c);             // paper Fig. 24
Experiment surge_vs_aws(const Context& c);     // paper Fig. 25
Experiment polar(const Context& c);            // polar diagram, VMG, no-go angle
Experiment coast_down(const Context& c);       // energy is dissipated
Experiment stability(const Context& c);        // GZ curve, natural periods

/// Every experiment (quick: the reduced set of each).
std::vector<Experiment> run_suite(const Context& c);

}  // namespace brisa::validation
