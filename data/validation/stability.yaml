# Validation experiment 'stability' (brisa validate, docs/validation.md): calm water at rest: GZ curve and heave/roll/pitch free decay.
# brisa validate sweeps its parameters over this base; `brisa sim` runs it
# as written (one representative run).
version: 1
name: validation stability
boat: eboat
duration_s: 30
dt_s: 0.01
seed: 0
start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 0}
wind: {model: constant, speed_kn: 0, from_deg: 0}
waves: {model: none}
controller:
  type: scripted
  commands:
    - {t_s: 0, rudder_deg: 0}
