# Validation experiment 'surge_vs_aws' (brisa validate, docs/validation.md): straight courses, true wind 2-6 m/s from several angles, best sheet (paper Fig. 25).
# brisa validate sweeps its parameters over this base; `brisa sim` runs it
# as written (one representative run).
version: 1
name: validation surge_vs_aws
boat: eboat
duration_s: 60
dt_s: 0.01
seed: 0
start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 1}
wind: {model: constant, speed_kn: 8, from_deg: 90}
waves: {model: none}
controller:
  type: scripted
  commands:
    - {t_s: 0, heading_deg: 0, sheet_deg: 45}
