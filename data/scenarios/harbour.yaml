# Harbour (world demo): the E-Boat motors out through a channel of buoys
# (red on the east side, green on the west), turns away from an island north
# of the channel and keeps ahead of a vessel crossing from the west, steered
# by scripted heading commands (the autopilot). Light wind.
# `brisa sim data/scenarios/harbour.yaml --out out/harbour`; the summary's
# "collided" says whether the hull touched anything. Reference: docs/world.md.
version: 1
name: harbour channel, island and a crossing vessel
boat: eboat
duration_s: 90
dt_s: 0.01
seed: 0

start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 0}
wind: {model: constant, speed_kn: 6, from_deg: 200}
waves: {model: none}

obstacles:
  - {type: buoy, name: red_1, north_m: 30, east_m: 6, radius_m: 0.6}
  - {type: buoy, name: green_1, north_m: 30, east_m: -6, radius_m: 0.6}
  - {type: buoy, name: red_2, north_m: 60, east_m: 6, radius_m: 0.6}
  - {type: buoy, name: green_2, north_m: 60, east_m: -6, radius_m: 0.6}
  - {type: buoy, name: red_3, north_m: 90, east_m: 6, radius_m: 0.6}
  - {type: buoy, name: green_3, north_m: 90, east_m: -6, radius_m: 0.6}
  - {type: island, name: island, polygon: [[140, -10], [150, 30], [200, 45], [215, 10], [185, -5], [175, 15], [160, 0]]}
  - type: box
    name: vessel
    north_m: 70
    east_m: -90
    length_m: 6
    width_m: 2
    heading_deg: 90
    motion: {velocity_ne_mps: [0, 1.2]}   # crosses the channel eastward behind the boat

waypoints:
  tolerance_m: 8
  points: [[100, 0], [130, -45]]

controller:
  type: scripted
  commands:
    - {t_s: 0, heading_deg: 0, sheet_deg: 60, propeller: 3}
    - {t_s: 38, heading_deg: 300}
    - {t_s: 75, heading_deg: 270, propeller: 1}

output:
  log_period_s: 0.5
