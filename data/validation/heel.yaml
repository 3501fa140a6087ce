# Validation experiment 'heel' (brisa validate, docs/validation.md): beam wind, sail sheeted in, heading held; 0/20/25/30 kn (paper Fig. 24).
# brisa validate sweeps its parameters over this base; `brisa sim` runs it
# as written (one representative run).
version: 1
name: validation heel
boat: eboat
duration_s: 60
dt_s: 0.01
seed: 0
start: {north_m: 0, east_m: 0, heading_deg: 0, surge_mps: 0}
wind: {model: constant, speed_kn: 30, from_deg: 90}
waves: {model: none}
controller:
  type: scripted
  commands:
    - {t_s: 0, heading_deg: 0, sheet_deg: 0}
