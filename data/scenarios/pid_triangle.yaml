# The sailing PID (`controller: {type: pid}`, docs/agents.md) round a
# triangle in 10 kn of wind from the north with a small sea: a beat to a mark
# 80 m dead upwind (tacking or gybing on the laylines), a reach to the second
# mark, a broad reach back to the start. Sail only (propeller: false).
# Reference: docs/scenarios.md.
version: 1
name: PID triangle, 10 kn from the north
boat: eboat
duration_s: 600
dt_s: 0.01
seed: 0

start: {north_m: 0, east_m: 0, heading_deg: 90, surge_mps: 0}

wind:
  model: constant
  speed_kn: 10
  from_deg: 0

waves:
  model: gerstner
  significant_height_m: 0.2
  peak_period_s: 2.5
  from_deg: 10

waypoints:
  tolerance_m: 5
  points: [[80, 0], [40, 60], [0, 0]]   # [north_m, east_m]

controller:
  type: pid
  period_s: 2        # the control period its gains are tuned for
  propeller: false

output:
  log_period_s: 1.0
