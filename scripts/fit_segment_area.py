"""Coefficients of the hull strips' segment-area polynomial
(src/sim/physics/segment_area.h; docs/equations.md #9).

The immersed area of a strip's half-disc of radius R at immersion ratio
u = h/R is A/R^2 = acos(1 - u) - (1 - u) sqrt(2u - u^2). In s = sqrt(u) it
is odd, and its s and s^2 terms vanish, so A/R^2 = s u Q(u) with Q analytic
on [0, 1] (the nearest singularity is the branch point of sqrt(2 - u) at
u = 2). This interpolates Q at the 16 Chebyshev nodes of [0, 1] in 50-digit
arithmetic, prints the coefficients of u^0..u^15 as C++ hex literals, and
the largest error of s u Q(u) evaluated in doubles (the header's Estrin
order) against the exact area on 20 001 points.

    /usr/bin/python3 scripts/fit_segment_area.py      (needs python3-mpmath)
"""
import math

import mpmath as mp

mp.mp.dps = 50
DEGREE = 15


def area_ratio_exact(u):
    u = mp.mpf(u)
    return mp.acos(1 - u) - (1 - u) * mp.sqrt(2 * u - u * u)


def q_exact(u):
    u = mp.mpf(u)
    if u == 0:
        return 4 * mp.sqrt(2) / 3  # the limit: A/R^2 ~ (4 sqrt 2 / 3) u^(3/2)
    return area_ratio_exact(u) / (u * mp.sqrt(u))


def fit():
    n = DEGREE + 1
    nodes = [(mp.cos(mp.pi * (k + mp.mpf(1) / 2) / n) + 1) / 2 for k in range(n)]
    vandermonde = mp.matrix([[x**j for j in range(n)] for x in nodes])
    c = mp.lu_solve(vandermonde, mp.matrix([q_exact(x) for x in nodes]))
    return [float(c[j]) for j in range(n)]


def evaluate(c, u):
    """As segment_area_ratio() in the header: Estrin's scheme, then s u Q."""
    u2 = u * u
    u4 = u2 * u2
    u8 = u4 * u4
    p = [c[2 * j] + c[2 * j + 1] * u for j in range(8)]
    q = ((p[0] + u2 * p[1]) + u4 * (p[2] + u2 * p[3])) + u8 * ((p[4] + u2 * p[5]) + u4 * (p[6] + u2 * p[7]))
    return (math.sqrt(u) * u) * q


def main():
    c = fit()
    for j, v in enumerate(c):
        print(f"c{j:<2d} = {v.hex():>24s}  # {v:.17g}")
    worst_abs = worst_rel = 0.0
    for i in range(1, 20001):
        u = i / 20000
        exact = area_ratio_exact(u)
        err = abs(mp.mpf(evaluate(c, u)) - exact)
        worst_abs = max(worst_abs, float(err))
        worst_rel = max(worst_rel, float(err / exact))
    print(f"largest error over u in (0, 1]: {worst_abs:.2e} absolute, {worst_rel:.2e} relative")


if __name__ == "__main__":
    main()
