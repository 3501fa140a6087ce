# Validation experiment 'polar' (brisa validate, docs/validation.md): steady speed over true wind angle for 4/8/12/16 kn, best sheet per point.
# brisa validate sweeps its parameters over this base; `brisa sim` runs it
# as written (one representative run).
version: 1
name: validation polar
boat: eboat
duration_s: 90
dt_s: 0.01
seed: 0
start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 1}
wind: {model: constant, speed_kn: 12, from_deg: 90}
waves: {model: none}
controller:
  type: scripted
  commands:
    - {t_s: 0, heading_deg: 0, sheet_deg: 45}
