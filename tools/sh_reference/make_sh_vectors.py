#!/usr/bin/python3
"""Independent high-precision test vectors for the real spherical harmonics of src/sh.

How it was run (from the repository root, Debian 12, /usr/bin/python3 with mpmath 1.2.1):

    /usr/bin/python3 tools/sh_reference/make_sh_vectors.py tests/sh/data/sh_reference_values.txt

It shares no code with the C++ evaluator (which uses the three-term recurrence): here
P_l^m(z) = (1 - z^2)^(m/2) d^m/dz^m P_l(z) is evaluated from the explicit polynomial
P_l(z) = 2^-l sum_k (-1)^k C(l,k) C(2l-2k,l) z^(l-2k) with exact integer coefficients, and
(1 - z^2)^(1/2) = hypot(x, y); the normalisation sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!) uses exact
factorials. That is the "never in floating point" route of docs/background.md section 3.1, made
safe by working at 60 + 1.2 l significant digits (the polynomial's terms cancel by up to
~10^(0.4 l) near the poles). About 2% of the values, chosen at random, are recomputed at twice
the precision and must agree to 1e-40. (mpmath.legenp, a hypergeometric route, fails to converge
near the poles at high order, which is why it is not used.)

Convention (docs/conventions.md "Spherical harmonics"): y_l^0 = Pbar_l^0(cos t),
y_l^{+m} = sqrt2 Pbar_l^m(cos t) cos(m p), y_l^{-m} = sqrt2 Pbar_l^m(cos t) sin(m p), no
Condon-Shortley phase, Pbar_l^m = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!) P_l^m.

Output: one line per value, "l k x y z value" with x, y, z written as exact double values
(%.17g) of a unit vector in the SH frame; theta and phi are recomputed from those doubles in
high precision, so the C++ side evaluates at exactly the same point.
"""
import math
import random
import sys

import mpmath as mp

DIGITS = 60

_POLY_CACHE = {}


def legendre_derivative(l, m, z):
    """d^m/dz^m P_l(z) from exact integer polynomial coefficients (no Condon-Shortley phase)."""
    key = (l, m)
    if key not in _POLY_CACHE:
        terms = []  # (integer coefficient, power) of 2^l d^m/dz^m P_l
        for k in range(l // 2 + 1):
            power = l - 2 * k
            if power < m:
                continue
            coefficient = (-1) ** k * math.comb(l, k) * math.comb(2 * l - 2 * k, l)
            falling = 1
            for i in range(m):
                falling *= power - i
            terms.append((coefficient * falling, power - m))
        _POLY_CACHE[key] = terms
    total = mp.mpf(0)
    for coefficient, power in _POLY_CACHE[key]:
        total += coefficient * z ** power
    return total / mp.mpf(2) ** l


def real_sh(l, k, x, y, z):
    """y_l^k at the direction (x, y, z) (need not be exactly unit: normalised here)."""
    x, y, z = mp.mpf(x), mp.mpf(y), mp.mpf(z)
    r = mp.sqrt(x * x + y * y + z * z)
    rho = mp.sqrt(x * x + y * y)
    cos_t = z / r
    phi = mp.atan2(y, x)
    m = abs(k)
    if rho == 0 and m > 0:
        return mp.mpf(0)
    legendre = legendre_derivative(l, m, cos_t) * (rho / r) ** m
    norm = mp.sqrt((2 * l + 1) / (4 * mp.pi) * mp.factorial(l - m) / mp.factorial(l + m))
    value = norm * legendre
    if k > 0:
        value *= mp.sqrt(2) * mp.cos(m * phi)
    elif k < 0:
        value *= mp.sqrt(2) * mp.sin(m * phi)
    return value


def directions():
    """Poles, near-poles, the sin(theta) = 1/e underflow zone, the equator and random points."""
    def from_angles(theta, phi):
        return (float(mp.sin(theta) * mp.cos(phi)), float(mp.sin(theta) * mp.sin(phi)),
                float(mp.cos(theta)))
    dirs = [(0.0, 0.0, 1.0), (0.0, 0.0, -1.0)]
    dirs.append(from_angles(mp.mpf('1e-6'), mp.mpf('0.3')))
    dirs.append(from_angles(mp.pi - mp.mpf('1e-3'), mp.mpf('2.1')))
    dirs.append(from_angles(mp.asin(1 / mp.e), mp.mpf('-1.2')))           # z = +0.93
    dirs.append(from_angles(mp.pi - mp.asin(1 / mp.e), mp.mpf('2.9')))    # z = -0.93
    dirs.append(from_angles(mp.pi / 2, mp.mpf('0.77')))
    rng = random.Random(20150731)
    for _ in range(3):
        dirs.append(from_angles(mp.acos(rng.uniform(-1, 1)), rng.uniform(-3.14, 3.14)))
    return dirs


def orders(l, rng):
    """All orders for small l; a fixed sample (always with 0, +-1, +-l, +-l/e) for large l."""
    if l <= 150:
        return list(range(-l, l + 1))
    picks = {0, 1, -1, l, -l, l - 1, int(l / mp.e), -int(l / mp.e), int(0.37 * l) + 3}
    while len(picks) < 16:
        picks.add(rng.randint(-l, l))
    return sorted(picks)


def main():
    out_path = sys.argv[1]
    rng = random.Random(7)
    degrees = [0, 1, 2, 3, 4, 5, 8, 13, 21, 40, 80, 150, 300, 600, 1000]
    lines = []
    for d in directions():
        for l in degrees:
            for k in orders(l, rng):
                digits = DIGITS + int(1.2 * l)
                mp.mp.dps = digits
                value = real_sh(l, k, *d)
                if rng.random() < 0.02:  # spot-check that the working precision sufficed
                    mp.mp.dps = 2 * digits
                    again = real_sh(l, k, *d)
                    assert abs(again - value) <= mp.mpf(10) ** (-40) * max(1, abs(value)), (l, k, d)
                lines.append('%d %d %.17g %.17g %.17g %s' % (l, k, d[0], d[1], d[2],
                                                             mp.nstr(value, 25)))
    with open(out_path, 'w') as f:
        f.write('# l k x y z y_l^k  (tools/sh_reference/make_sh_vectors.py, mpmath %s)\n'
                % mp.__version__)
        f.write('\n'.join(lines) + '\n')
    print('wrote', len(lines), 'values to', out_path)


if __name__ == '__main__':
    main()
