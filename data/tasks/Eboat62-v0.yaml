# Eboat62-v0 (paper Table 2, §5.2.2): reach a waypoint 100 m away under sail
# alone (sail + rudder, no propeller); reward = paper Algorithm 2 (with no
# propeller its penalty terms are 0). Reference: docs/tasks.md.
version: 1
id: Eboat62-v0
description: Sail + rudder (no propeller) to one waypoint 100 m away (paper Table 2).
boat: eboat
control_period_s: 2.0        # one env step (the original's mission-control period)
physics_dt_s: 0.01           # RK4 step (the original's Gazebo step)
max_episode_steps: 300       # truncated on the 300th step

actions: [sheet, rudder]             # each in [-1, 1]

observations:                # raw value scaled to [-1, 1] over [low, high], clipped
  - {name: distance}                          # [0, D_max] m
  - {name: trajectory_angle, low: -180, high: 180}   # deg, + = waypoint to starboard
  - {name: surge, low: -5, high: 5}           # m/s
  - {name: aws, low: 0, high: 20}             # m/s
  - {name: awa, low: -180, high: 180}         # deg, 0 = head to wind, + = from starboard

reset:                       # paper §5.2.2: uniform draws at every reset
  wind_speed_mps: {uniform: [2, 6]}
  wind_from_deg: {uniform: [-180, 180]}
  heading_deg: {uniform: [-180, 180]}
  waypoint_distance_m: 100
  waypoint_bearing_deg: 0

reward:                      # paper Algorithm 2
  success_radius_m: 5
  dmax_factor: 1.25
  progress_propeller_cut: 0.9
  regress_gain: 1.0
  regress_propeller_penalty: 0.01
