"""Coefficients of the foils' arctangent polynomial (src/core/fast_atan.h).

After the reduction to |x| <= tan(pi/8), atan x = x + x z P(z), z = x^2.
This interpolates P at the 8 Chebyshev nodes of [0, tan^2(pi/8)] in
50-digit arithmetic, prints the coefficients of z^0..z^7 as C++ hex
literals, and the largest error of x + x z P(z) (exact arithmetic, the
polynomial's own error) on 4 000 points.

    /usr/bin/python3 scripts/fit_atan.py      (needs python3-mpmath)
"""
import mpmath as mp

mp.mp.dps = 50
TERMS = 8
X_MAX = mp.tan(mp.pi / 8)


def p_exact(z):
    z = mp.mpf(z)
    if z == 0:
        return mp.mpf(-1) / 3
    x = mp.sqrt(z)
    return (mp.atan(x) - x) / (x * z)


def main():
    z_max = X_MAX**2
    nodes = [(mp.cos(mp.pi * (k + mp.mpf(1) / 2) / TERMS) + 1) / 2 * z_max for k in range(TERMS)]
    vandermonde = mp.matrix([[z**j for j in range(TERMS)] for z in nodes])
    c = mp.lu_solve(vandermonde, mp.matrix([p_exact(z) for z in nodes]))
    coeffs = [float(c[j]) for j in range(TERMS)]
    for j, v in enumerate(coeffs):
        print(f"c{j} = {v.hex():>24s}  # {v:.17g}")
    worst = 0
    for i in range(1, 4001):
        x = X_MAX * mp.mpf(i) / 4000
        z = x * x
        p = mp.mpf(0)
        for v in reversed(coeffs):
            p = p * z + v
        worst = max(worst, abs(x + x * z * p - mp.atan(x)))
    print(f"largest error over |x| <= tan(pi/8): {mp.nstr(worst, 3)} rad")


if __name__ == "__main__":
    main()
