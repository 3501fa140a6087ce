#include "validation/experiments.h"

namespace brisa::validation {

// Each experiment, and a failed check "<id>.no_run_diverged" for one whose
// runs diverged (their metrics come from a truncated log).
std::vector<Experiment> run_suite(const Context& c) {
  using Run = Experiment (*)(const Context&);
  const Run runs[] = {acceleration, turning, turn_full_speed, tack, heel, surge_vs_aws, polar, coast_down, stability};
  std::vector<Experiment> out;
  for (Run run : runs) {
    int diverged = 0;
    Context counted = c;
    counted.diverged_runs = &diverged;
    out.push_back(run(counted));
    if (diverged > 0) {
      Experiment& e = out.back();
      e.checks.push_back(rule(e.id + ".no_run_diverged", "ARCHITECTURE.md (divergence is flagged)", diverged, "runs",
                              "0 runs diverged", false));
    }
  }
  return out;
}

}  // namespace brisa::validation
