# Eboat53-v0 with the original code's semantics (spec §9.3), for users who
# come from it: the boat starts heading at the waypoint; wind speed and
# direction from the original's discrete sets; Yara's observation signs and
# scaling; propeller level truncated toward 0; its reward constants (success
# at 5.1 m, D_max = 1.2 D_0, regression counted twice). Not copied: the
# unclipped observations (Brisa clips to [-1, 1]), the unseeded global RNG,
# the 2 s of drift before the first observation. Reference: docs/tasks.md.
version: 1
id: Eboat53-v0
description: The original Eboat53-v0 (sail + rudder + propeller, waypoint dead ahead, discrete winds).
boat: eboat
control_period_s: 2.0
physics_dt_s: 0.01
max_episode_steps: 302       # the original truncates when step_count > 300, i.e. on the 302nd step

actions: [sheet, rudder, propeller]
propeller_mapping: truncate  # level = int(5 a)

observations:                # the original's rescaleObs
  - {name: distance}                                   # 2 d / D_max - 1
  - {name: trajectory_angle_yara, low: -180, high: 180}  # deg / 180, + = waypoint to port
  - {name: surge, low: -10, high: 10}                  # m/s / 10
  - {name: aws, low: 0, high: 30}                      # m/s / 15 - 1
  - {name: awa_yara, low: -180, high: 180}             # deg / 180, 0 = running

reset:
  # 5..12 kn with the original's 0.51444 m/s per knot
  wind_speed_mps: {choice: [2.572, 3.087, 3.601, 4.116, 4.630, 5.144, 5.659, 6.173]}
  # the original's 24 directions theta (where the wind blows TO, clockwise
  # from the bow) as compass FROM directions theta + 180 with the bow north
  wind_from_deg: {choice: [5, 30, 45, 60, 75, 90, 105, 120, 135, 150, 165, 175,
                           -175, -165, -150, -135, -120, -105, -90, -75, -60, -45, -30, -5]}
  heading_deg: 0
  waypoint_distance_m: 100
  waypoint_bearing_deg: 0

reward:
  success_radius_m: 5.1
  dmax_factor: 1.2
  progress_propeller_cut: 0.9
  regress_gain: 2.0
  regress_propeller_penalty: 0.01
