#!/usr/bin/env python3
"""The offline check behind kSeriesError in shaders/residual.comp (docs/method.md "Taps placed by a series").

The residual pass places a footprint's taps by the second-order series of the equirect mapping
about the footprint's centre r: for a tangent offset a e_theta + b e_phi,
    theta' = theta + a + (b^2 / 2) cot(theta),  phi' = phi + b / sin(theta) - a b cos(theta) / sin^2(theta).
The shader assumes the tap lands within kSeriesError * rho^3 / sin^2(theta) of arc of the exact
normalize(r + u dr/dx + v dr/dy), rho = (|dr/dx| + |dr/dy|) / 2. This samples random
parallelograms (theta in [0.2, pi - 0.2], |dr/dx|, |dr/dy| up to ~0.5 rad) and prints the worst
ratio of arc error to rho^3 / sin^2(theta). Where the cubic term rules (rho up to 0.2 rad) it must
stay below the shader's 0.34 (the exit status says); beyond, near a pole, higher orders add to it,
and the line for rho above 0.2 says by how much the shader's bound understates the error there.

It also prints the session-17 probe (not kept, docs/method.md): the series about the centre c of
one of k x k blocks of the taps, where c = r + u_c dr/dx + v_c dr/dy is not unit and dr/dx, dr/dy
are not tangent to it. With the radial part q of the offset divided out to second order (tangent
offset t (1 - q)) the factor, with rho the block's own and theta the block centre's, stays near
the whole parallelogram's; without it the error is of order rho_pixel rho_block^2.

Run: build/bench-venv/bin/python bench/series_bound.py [--trials N] [--no-blocks]  (numpy; ~15 s);
ctest runs it as SeriesBound with --no-blocks, which reads kSeriesError from the shader.
"""
import argparse
import os
import re

import numpy as np

SHADER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "shaders", "residual.comp")


def shader_series_error():
    """kSeriesError as shaders/residual.comp declares it."""
    found = re.search(r"const float kSeriesError = ([0-9.]+);", open(SHADER).read())
    if not found:
        raise SystemExit(f"{SHADER}: no `const float kSeriesError = ...;` to check")
    return float(found.group(1))


def coordinates(d):
    """(phi, theta) of directions d (any length), y up. phi's origin and sense differ from
    shaders/include/equirect.glsl's; an arc error does not depend on them."""
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    return np.arctan2(d[..., 2], d[..., 0]), np.arccos(np.clip(d[..., 1], -1.0, 1.0))


def series(c, dx, dy, U, V, radial_correction):
    """The series' (phi, theta) for the taps c + U dx + V dy (U, V arrays), about the centre c."""
    n = np.linalg.norm(c)
    r = c / n
    s = np.sqrt(1.0 - r[1] ** 2)
    e_theta = np.array([r[1] * r[0] / s, -s, r[1] * r[2] / s])
    e_phi = np.array([-r[2] / s, 0.0, r[0] / s])
    a1 = (U * np.dot(dx, e_theta) + V * np.dot(dy, e_theta)) / n
    b1 = (U * np.dot(dx, e_phi) + V * np.dot(dy, e_phi)) / n
    shrink = 1.0 - (U * np.dot(dx, r) + V * np.dot(dy, r)) / n if radial_correction else 1.0
    phi, theta = coordinates(r)
    return (phi + b1 * shrink / s - a1 * b1 * r[1] / s ** 2,
            theta + a1 * shrink + 0.5 * b1 * b1 * r[1] / s)


def factors(rng, trials, blocks, radial_correction):
    """(rho, arc error / (rho^3 / sin^2 theta)) of `trials` random parallelograms, or blocks of them."""
    found = []
    for _ in range(trials):
        theta = rng.uniform(0.2, np.pi - 0.2)
        phi = rng.uniform(-np.pi, np.pi)
        r = np.array([np.sin(theta) * np.cos(phi), np.cos(theta), np.sin(theta) * np.sin(phi)])
        t1 = np.cross(r, rng.normal(size=3))
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(r, t1)
        m = rng.normal(size=(2, 2)) * rng.uniform(0.01, 0.3)
        dx, dy = m[0, 0] * t1 + m[0, 1] * t2, m[1, 0] * t1 + m[1, 1] * t2
        k = blocks if blocks == 1 else int(rng.integers(2, blocks + 1))
        bi, bj = rng.integers(0, k, 2)
        u_c, v_c = (bi + 0.5) / k - 0.5, (bj + 0.5) / k - 0.5
        c = r + u_c * dx + v_c * dy
        U, V = rng.uniform(-0.5 / k, 0.5 / k, 64), rng.uniform(-0.5 / k, 0.5 / k, 64)
        phi_s, theta_s = series(c, dx, dy, U, V, radial_correction)
        phi_e, theta_e = coordinates(c[None, :] + U[:, None] * dx + V[:, None] * dy)
        d_phi = (phi_s - phi_e + np.pi) % (2 * np.pi) - np.pi
        arc = np.sqrt((theta_s - theta_e) ** 2 + (np.sin(theta_e) * d_phi) ** 2).max()
        rho = 0.5 * (np.linalg.norm(dx) + np.linalg.norm(dy)) / k
        sin2 = 1.0 - (c[1] / np.linalg.norm(c)) ** 2
        found.append((rho, arc * sin2 / rho ** 3))
    return np.array(found)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=10000)
    parser.add_argument("--no-blocks", dest="blocks", action="store_false", help="only the shader's own bound (ctest)")
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    bound = shader_series_error()

    def worst(rows, wide):
        chosen = rows[rows[:, 0] > 0.2] if wide else rows[rows[:, 0] <= 0.2]
        return chosen[:, 1].max() if len(chosen) else float("nan")  # nan: no sample there (few --trials)
    whole = factors(rng, args.trials, 1, True)
    print(f"whole parallelogram about r: worst arc error {worst(whole, False):.3f} rho^3 / sin^2 theta for rho "
          f"<= 0.2 rad (shader's kSeriesError {bound}), {worst(whole, True):.3f} above")
    for correction in (True, False) if args.blocks else ():
        rows = factors(rng, args.trials, 4, correction)
        print(f"blocks (2..4 a side) {'with' if correction else 'without'} the radial correction: "
              f"{worst(rows, False):.3f} for rho <= 0.2, {worst(rows, True):.3f} above")
    return 0 if worst(whole, False) <= bound else 1


if __name__ == "__main__":
    raise SystemExit(main())
