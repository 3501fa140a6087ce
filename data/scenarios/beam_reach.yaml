# The demo (`make demo`): the E-Boat starts on a beam reach in 12 kn of wind
# from the west with a small JONSWAP sea, heading north, with a few light
# open-loop rudder commands. Open loop, the weather helm of the eased sail
# rounds the boat up toward close-hauled (about 320 deg) and it slows; the
# sailing PID (`controller: {type: pid}`) steers: see pid_triangle.yaml.
# Reference: docs/scenarios.md.
version: 1
name: beam reach, 12 kn, small sea
boat: eboat
duration_s: 120
dt_s: 0.01
seed: 0

start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 0.5}

wind:
  model: constant
  speed_kn: 12
  from_deg: 270          # from the west: the port beam at heading 000

waves:
  model: gerstner
  significant_height_m: 0.3
  peak_period_s: 3.0
  from_deg: 250
  spectrum: jonswap
  components: 8
  spread_deg: 30
  steepness: 0.5

waypoints:
  tolerance_m: 10
  points: [[50, -5], [100, -10], [150, -15], [190, -20]]

controller:
  type: scripted
  commands:
    - {t_s: 0, rudder_deg: 3, sheet_deg: 45, propeller: 0}
    - {t_s: 60, rudder_deg: 2}            # sheet and propeller keep their values
    - {t_s: 90, rudder_deg: 3.5}

output:
  log_period_s: 0.1
  forces: false
