"""How far the hull strips' circular-segment area holds as the boat heels
(docs/boat.md, Buoyancy grid). A strip is a half-cylinder of radius R with a
flat deck through its axis; Brisa takes its immersed area as the circular
segment below the waterline, which is the half-disk's only while the deck
edge stays dry. This integrates the heeled half-disk of the E-Boat's
leeward strip row (y = +0.45 m) on a grid, the body origin held at its rest
depth (0.094 m), and prints both areas.

    /usr/bin/python3 scripts/strip_heel_area.py
"""
import math

import numpy as np

R = 0.4              # strip radius [m] (data/boats/eboat.yaml)
ROW_Y = 0.45         # the strip rows are 0.9 m apart
AXIS_ABOVE = R - 0.094  # the axis above the waterline at rest [m]


def areas(heel_deg: float, n: int = 2000):
    phi = math.radians(heel_deg)
    d = -AXIS_ABOVE + ROW_Y * math.sin(phi)  # axis depth below the waterline (+ down)
    h = min(max(R + d, 0.0), R)
    c = R - h
    segment = R * R * math.acos(c / R) - c * math.sqrt(max(0.0, 2 * R * h - h * h))
    xs = np.linspace(-R, R, n)
    x, z = np.meshgrid(xs, xs)  # section plane: x along body y, z along body z (down)
    half_disk = (x * x + z * z <= R * R) & (z >= 0.0)
    wet = d + x * math.sin(phi) + z * math.cos(phi) >= 0.0
    return segment, float(np.sum(half_disk & wet)) * (xs[1] - xs[0]) ** 2


print("| heel [deg] | segment area [m^2] | heeled half-disk [m^2] | segment / half-disk |")
print("|---|---|---|---|")
for heel in (0, 10, 20, 22, 25, 30, 40):
    seg, true = areas(heel)
    print(f"| {heel} | {seg:.4f} | {true:.4f} | {seg / true:.3f} |")
