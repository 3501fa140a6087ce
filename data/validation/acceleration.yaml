# Validation experiment 'acceleration' (brisa validate, docs/validation.md): from rest, no wind, calm; propeller levels 1-5 (paper Fig. 20).
# brisa validate sweeps its parameters over this base; `brisa sim` runs it
# as written (one representative run).
version: 1
name: validation acceleration
boat: eboat
duration_s: 60
dt_s: 0.01
seed: 0
start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 0}
wind: {model: constant, speed_kn: 0, from_deg: 0}
waves: {model: none}
controller:
  type: scripted
  commands:
    - {t_s: 0, propeller: 5}
