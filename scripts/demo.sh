#!/usr/bin/env bash
# `make demo`: the paper's seven-waypoint mission (data/scenarios/
# seven_waypoints.yaml) sailed by the PID and the shipped PPO and SAC
# policies; prints the comparison and the path of report.html.
# Usage: scripts/demo.sh path/to/brisa
set -euo pipefail
brisa="${1:?usage: scripts/demo.sh path/to/brisa}"
brisa="$(cd "$(dirname "$brisa")" && pwd)/$(basename "$brisa")"
cd "$(dirname "$0")/.."

out=out/mission
"$brisa" mission data/scenarios/seven_waypoints.yaml --controllers pid,ppo,sac --out "$out"
echo
echo "Outputs in $out: mission.json (per controller: waypoints, times, distance, propeller"
echo "energy, points of sail), pid.csv / ppo.csv / sac.csv (every 2 s), figures, report.md."
echo "Open the report: $(pwd)/$out/report.html"
