#!/usr/bin/env python3
"""Coefficients of the polynomials in crates/kinematics/src/lanes/math.rs, and their accuracy.

    pip install mpmath && python3 tools/fit_lanes_math.py

Fits, with 50-digit arithmetic (mpmath's Chebyshev interpolation, near minimax):
  ATAN: Q(u) = (atan(sqrt u)/sqrt u - 1)/u on 0 <= u <= 0.3^2,  degree 8   (atan x = x + x u Q(u))
  ASIN: Q(u) = (asin(sqrt u)/sqrt u - 1)/u on 0 <= u <= 0.3^2,  degree 8   (asin x = x + x u Q(u))
  EXP:  E(r) = (exp(r) - 1 - r)/r^2   on |r| <= ln 2 / 2,      degree 10  (exp r = 1 + (r + r^2 E(r)))
and prints them highest degree first, then the worst error in ulp of the double-precision
evaluation (the same operations, in the same order, as math.rs) against the exact function on
random arguments.
"""
import math
import random

import mpmath as mp

mp.mp.dps = 50


def q_of(f, at_zero):
    """Q(u) = (f(sqrt u)/sqrt u - 1)/u, its limit at u = 0 given."""

    def q(u):
        u = mp.mpf(u)
        if u == 0:
            return at_zero
        s = mp.sqrt(u)
        return (f(s) / s - 1) / u

    return q


q_atan = q_of(mp.atan, mp.mpf(-1) / 3)
q_asin = q_of(mp.asin, mp.mpf(1) / 6)


def e_exp(r):
    r = mp.mpf(r)
    if r == 0:
        return mp.mpf(1) / 2
    return (mp.exp(r) - 1 - r) / r**2


def horner(c, u):
    p = c[0]
    for k in c[1:]:
        p = p * u + k
    return p


def ulps(y, exact):
    return abs(float((mp.mpf(y) - exact) / math.ulp(abs(float(exact)) or 5e-324)))


def main():
    small = 0.3
    ln2_hi = float.fromhex("0x1.62e42fee00000p-1")
    ln2_lo = float.fromhex("0x1.a39ef35793c76p-33")
    fits = {
        "ATAN": [float(c) for c in mp.chebyfit(q_atan, [0, small**2], 9)],
        "ASIN": [float(c) for c in mp.chebyfit(q_asin, [0, small**2], 9)],
        "EXP": [float(c) for c in mp.chebyfit(e_exp, [-math.log(2) / 2, math.log(2) / 2], 11)],
    }
    for name, c in fits.items():
        print(f"const {name}: [f64; {len(c)}] = [")
        for k in c:
            print(f"    {k!r},")
        print("];")
    rng = random.Random(1)
    for name, f in (("ATAN", mp.atan), ("ASIN", mp.asin)):
        c = fits[name]
        worst = 0.0
        for i in range(50_000):
            x = rng.uniform(-small, small) if i % 2 else small * rng.random() ** 4
            u = x * x
            worst = max(worst, ulps(x + x * (u * horner(c, u)), f(mp.mpf(x))))
        print(f"{name}: worst {worst:.3f} ulp")
    worst = 0.0
    for i in range(50_000):
        x = rng.uniform(-708, 709) if i % 3 else rng.uniform(-2, 2)
        t = x * math.log2(math.e) + 6755399441055744.0
        n = t - 6755399441055744.0
        r = (x - n * ln2_hi) - n * ln2_lo
        p = 1 + (r + r * r * horner(fits["EXP"], r))
        worst = max(worst, ulps(math.ldexp(p, int(n)), mp.exp(mp.mpf(x))))
    print(f"EXP: worst {worst:.3f} ulp")


if __name__ == "__main__":
    main()
