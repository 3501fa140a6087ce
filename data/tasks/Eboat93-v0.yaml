# Eboat93-v0 (paper Table 2): Eboat63-v0 plus obstacle detection in a 120 deg
# arc ahead: the observation adds the 5 sector minima of the bow ray scanner
# (121 rays over +-60 deg, 60 m; spec §7), and one 1.5 x 1.5 m box stands
# between the start and the waypoint (placed as the original's Eboat103
# box, spec §9.4: 40-80 m along the line, -5..5 m across, none in 1 of 12
# episodes). A hull contact ends the episode with -1 and info["collided"].
# Reference: docs/tasks.md.
version: 1
id: Eboat93-v0
description: Sail + rudder + propeller (penalised) to a waypoint 100 m away past a box, with a 120 deg ray scanner (paper Table 2).
boat: eboat
control_period_s: 2.0
physics_dt_s: 0.01
max_episode_steps: 300

actions: [sheet, rudder, propeller]
propeller_mapping: round

observations:
  - {name: distance}
  - {name: trajectory_angle, low: -180, high: 180}
  - {name: surge, low: -5, high: 5}
  - {name: aws, low: 0, high: 20}
  - {name: awa, low: -180, high: 180}
  - {name: sector_port_outer, low: 0, high: 60}       # m
  - {name: sector_port, low: 0, high: 60}
  - {name: sector_ahead, low: 0, high: 60}
  - {name: sector_starboard, low: 0, high: 60}
  - {name: sector_starboard_outer, low: 0, high: 60}

reset:
  wind_speed_mps: {uniform: [2, 6]}
  wind_from_deg: {uniform: [-180, 180]}
  heading_deg: {uniform: [-180, 180]}
  waypoint_distance_m: 100
  waypoint_bearing_deg: 0

obstacle:
  length_m: 1.5
  width_m: 1.5
  ahead_m: {uniform: [40, 80]}
  lateral_m: {uniform: [-5, 5]}
  empty_probability: 0.0833    # 1/12, as the original parks the box away

reward:
  success_radius_m: 5
  dmax_factor: 1.25
  progress_propeller_cut: 0.9
  regress_gain: 1.0
  regress_propeller_penalty: 0.01
