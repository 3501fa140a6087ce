#!/usr/bin/env bash
# `make demo`: runs the beam-reach scenario into out/demo and says where the
# outputs are. Usage: scripts/demo.sh path/to/brisa
set -euo pipefail
brisa="${1:?usage: scripts/demo.sh path/to/brisa}"
brisa="$(cd "$(dirname "$brisa")" && pwd)/$(basename "$brisa")"
cd "$(dirname "$0")/.."

scenario=data/scenarios/beam_reach.yaml
out=out/demo
"$brisa" sim "$scenario" --out "$out"

echo
echo "Outputs of $scenario:"
echo "  $out/trajectory.csv          the state every 0.1 s (columns: docs/cli.md)"
echo "  $out/summary.json            distance, max roll, waypoints, final state"
echo "  $out/scenario.resolved.yaml  the scenario with every default filled in"
if [ -x /usr/bin/python3 ]; then
  /usr/bin/python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = s["final"]
print("Summary: %.0f s, %.1f m sailed (mean %.2f m/s), max |roll| %.1f deg, waypoints %d/%d,"
      " final heading %.0f deg, %.0fx real time"
      % (s["duration_s"], s["distance_m"], s["mean_sog_mps"], s["max_abs_roll_deg"],
         s["waypoints_reached"], s["waypoints_total"], f["heading_deg"], s["real_time_factor"]))
PY
fi
