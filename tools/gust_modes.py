#!/usr/bin/python3
"""The gust field's 32-mode autocorrelation (docs/weather.md, "Gusts"): the
mode mean of cos(omega_m s) at long lags for the fixed equal-probability
frequencies, and what frequencies drawn per seed inside their bins would do
(300 draws): the seeds' mean at long lags, each draw's largest long-lag
value and 1/e time.  Usage: /usr/bin/python3 tools/gust_modes.py [modes]"""
import sys

import numpy as np


def acf(u, lags):
    w = np.tan(0.5 * np.pi * u)  # tau = 1
    return np.cos(np.outer(lags, w)).mean(axis=1)


def main():
    m = int(sys.argv[1]) if len(sys.argv) > 1 else 32
    k = np.arange(m)
    long_lags = np.arange(3.0, 2000.0, 0.01)
    fixed = acf((k + 0.5) / m, long_lags)
    print(f"fixed, {m} modes: {acf((k + 0.5) / m, np.array([105.0]))[0]:.3f} at 105 tau; "
          f"max {fixed.max():.3f} at {long_lags[fixed.argmax()]:.0f} tau, min {fixed.min():.3f} at "
          f"{long_lags[fixed.argmin()]:.0f} tau")
    rng = np.random.default_rng(1)
    short, coarse = np.linspace(0.0, 3.0, 3001), np.arange(5.0, 2000.0, 0.5)
    mean, peak, t_e = np.zeros_like(coarse), [], []
    for _ in range(300):
        r = rng.random(m)
        r[-1] *= 0.5  # the top bin's inner half (its tail is infinite)
        u = (k + r) / m
        c = acf(u, coarse)
        mean += c / 300
        peak.append(np.abs(c).max())
        a = acf(u, short)
        t_e.append(short[np.argmax(a < np.exp(-1.0))])
    t_e = np.array(t_e)
    print(f"jittered, {m} modes, 300 draws: seeds' mean max |{np.abs(mean).max():.3f}| over 5-2000 tau; "
          f"each draw's max |acf| median {np.median(peak):.2f}; 1/e time off by > 10 %: "
          f"{100 * (np.abs(t_e - 1.0) > 0.1).mean():.0f} %")


if __name__ == "__main__":
    main()
