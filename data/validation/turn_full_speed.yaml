# Validation experiment 'turn_full_speed' (brisa validate, docs/validation.md): level 5 for 30 s, then rudder +60 deg (paper Fig. 22).
# brisa validate sweeps its parameters over this base; `brisa sim` runs it
# as written (one representative run).
version: 1
name: validation turn_full_speed
boat: eboat
duration_s: 90
dt_s: 0.01
seed: 0
start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 0}
wind: {model: constant, speed_kn: 0, from_deg: 0}
waves: {model: none}
controller:
  type: scripted
  commands:
    - {t_s: 0, heading_deg: 0, propeller: 5}
    - {t_s: 30, rudder_deg: 60}
