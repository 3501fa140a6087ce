# The paper's seven-waypoint mission (§5.2.3, Figs. 27-29; spec §10.6):
# from (0, 0) through seven waypoints 100 m apart, true wind 12 kn (6.17
# m/s) blowing toward the original's +x (east), i.e. FROM the west, calm
# water. The original's (x east, y north) waypoints (100, 0), (170.71,
# 70.71), (170.71, 170.71), (100, 241.42), (0, 241.42), (70.71, 170.71),
# (0, 100) are written here as [north_m, east_m]. `brisa mission` runs it
# with each controller (docs/mission.md); `brisa sim` runs it with the PID.
version: 1
name: seven waypoints, 12 kn from the west (paper Fig. 27)
boat: eboat
duration_s: 2400     # brisa sim: 4 x the seven legs at ~1 m/s; brisa mission uses its per-leg budget instead
dt_s: 0.01
seed: 0

start: {north_m: 0, east_m: 0, heading_deg: 90, surge_mps: 0}   # facing the first waypoint

wind:
  model: constant
  speed_kn: 12
  from_deg: 270

waves:
  model: none        # calm water, as in the paper's mission

waypoints:
  tolerance_m: 5     # the tasks' success radius
  leg_budget_s: 600  # per waypoint: a training episode (300 steps x 2 s)
  points: [[0, 100], [70.71, 170.71], [170.71, 170.71], [241.42, 100], [241.42, 0], [170.71, 70.71], [100, 0]]

controller:
  type: pid
  period_s: 2
  propeller: true

output:
  log_period_s: 1.0
