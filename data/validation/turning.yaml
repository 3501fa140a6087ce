# Validation experiment 'turning' (brisa validate, docs/validation.md): from rest, rudder +-60 deg, levels 1-5, 15 s (paper Fig. 21).
# brisa validate sweeps its parameters over this base; `brisa sim` runs it
# as written (one representative run).
version: 1
name: validation turning
boat: eboat
duration_s: 15
dt_s: 0.01
seed: 0
start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 0}
wind: {model: constant, speed_kn: 0, from_deg: 0}
waves: {model: none}
controller:
  type: scripted
  commands:
    - {t_s: 0, rudder_deg: 60, propeller: 5}
