# Validation experiment 'coast_down' (brisa validate, docs/validation.md): from 2 m/s, no propeller, no wind: the energy is dissipated.
# brisa validate sweeps its parameters over this base; `brisa sim` runs it
# as written (one representative run).
version: 1
name: validation coast_down
boat: eboat
duration_s: 60
dt_s: 0.01
seed: 0
start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 2}
wind: {model: constant, speed_kn: 0, from_deg: 0}
waves: {model: none}
controller:
  type: scripted
  commands:
    - {t_s: 0, rudder_deg: 0}
