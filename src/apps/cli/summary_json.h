// DIR/summary.json of `brisa sim` (SCENARIO_FORMAT.md keys, then extras).
#pragma once

#include <nlohmann/json.hpp>

#include "sim/io/scenario.h"
#include "sim/scenario_runner.h"

namespace brisa::cli {

/// The contract columns of a sample as a JSON object (same names as the CSV).
nlohmann::ordered_json sample_json(const TrajectorySample& s);

nlohmann::ordered_json summary_json(const Scenario& s, const RunStats& stats);

}  // namespace brisa::cli
