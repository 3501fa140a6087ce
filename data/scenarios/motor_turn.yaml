# Motoring in calm air and calm water: propeller level 5 from the start,
# then hard to starboard (rudder 60 deg) at t = 30 s — a turning circle.
version: 1
name: motor turn, propeller 5, rudder 60 at t = 30 s
boat: eboat
duration_s: 90
dt_s: 0.01
seed: 0

start: {north_m: 0, east_m: 0, heading_deg: 0}

controller:
  type: scripted
  commands:
    - {t_s: 0, rudder_deg: 0, sheet_deg: 0, propeller: 5}
    - {t_s: 30, rudder_deg: 60}

output:
  log_period_s: 0.1
  forces: true
