# Validation experiment 'tack' (brisa validate, docs/validation.md): close-hauled at 45 deg true wind angle, helm over at 40 s (paper Fig. 23); winds 4-12 kn.
# brisa validate sweeps its parameters over this base; `brisa sim` runs it
# as written (one representative run).
version: 1
name: validation tack
boat: eboat
duration_s: 80
dt_s: 0.01
seed: 0
start: {north_m: 0, east_m: 0, heading_deg: 45, surge_mps: 0}
wind: {model: constant, speed_kn: 12, from_deg: 0}
waves: {model: none}
controller:
  type: scripted
  commands:
    - {t_s: 0, heading_deg: 45, sheet_deg: 15}
    - {t_s: 40, rudder_deg: -60}
    - {t_s: 46, heading_deg: -45}
