# An afternoon in Guanabara Bay (docs/weather.md): the guanabara preset at
# Santos Dumont (SBRJ) from 14 h local time, the sea breeze from the south at
# its peak, with the preset's gusts and shifts, the sea of that wind over a
# 3 km fetch (fetch-limited), and the PID sailing the triangle of pid_triangle.yaml for an hour.
# Reference: docs/scenarios.md.
version: 1
name: Guanabara Bay sea breeze, 14 h
boat: eboat
duration_s: 3600
dt_s: 0.01
seed: 0

start: {north_m: 0, east_m: 0, heading_deg: 90, surge_mps: 0}

wind:
  model: guanabara
  station: sbrj          # sbrj (Santos Dumont) | sbgl (Galeao)
  start_hour: 14         # local solar hour at t = 0

waves:
  model: gerstner
  from_wind: true
  fetch_km: 3            # inside the bay

waypoints:
  tolerance_m: 5
  points: [[80, 0], [40, 60], [0, 0], [80, 0], [40, 60], [0, 0]]

controller:
  type: pid
  period_s: 2
  propeller: false

output:
  log_period_s: 1.0
