#!/usr/bin/env python3
"""How well can any single Gaussian per pixel do? The offline check behind docs/results.md
("What bounds any single-Gaussian kernel").

Per scene (the default and the three shared pairs of the benchmark; `--sh` mode, L = 15, 640x480)
it renders SSAA 16x16 (the reference), SSAA 2x2 and 4x4, `none`, plain ISD with its AOVs, and the
AOVs again at 4x the resolution. The 4x AOV holds the reflected direction at the 16 positions
SSAA 4x4 samples, which gives the mean and covariance of r over each pixel. A Gaussian with those
*true* moments is integrated against E_L offline: 7x7 Gauss-Hermite points on the tangent plane,
bilinear lookups in E_L's equirect image. `isd sh project` / `reconstruct` make that image at
2048x1024. The pixel's tint is taken as none / E_L(r). The printout is interior-mirror RMSE
against the reference for none, ISD, that Gaussian, SSAA 2x2 and SSAA 4x4, and for three kernels
beyond one Gaussian (session 4), integrated the same way:
- *box of the fitted J*: the pixel box pushed through the least-squares linear fit of the 16
  sub-pixel directions (a parallelogram, 8x8 Gauss-Legendre points): the pixel filter's own shape;
- *4 Gaussians, 2x data*: the mixture of the four half-pixel kernels a 2x G-buffer gives (AOVs at
  2x; each kernel from central differences of the fine reflected directions and its box-mean
  centre), summed instead of moment-matched into one Gaussian as `--footprint 2x` does;
- *4 kernels of a biquadratic*: a biquadratic least-squares fit to the 16 sub-pixel directions,
  split into four quarter-pixel Gaussians (the footprint as well as 16 samples can tell it).
Two more columns (session 8) split ISD's own kernel, read back from its AOVs, into its two parts:
the Gaussian with the true centre and ISD's covariance, and the one with ISD's centre and the true
covariance, which says which of the two estimates carries ISD's error. A last line gives the
share of the true-moment Gaussian's squared error held by footprints above 0.1 rad (sigma_major),
and another (session 14) says whether ISD's centre is off by a systematic sub-pixel shift or only
where r bends inside the pixel.

Run: build/bench-venv/bin/python bench/footprint_bound.py [--out-dir out/footprint_bound]
(about two minutes per scene here; needs the OpenEXR module of build/bench-venv).
"""
import argparse
import os
import subprocess
import sys

import numpy as np
import Imath
import OpenEXR

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ISD = os.path.join(ROOT, "build", "isd")
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "assets")
WIDTH, HEIGHT, LMAX = 640, 480, 15


def read_exr(path):
    f = OpenEXR.InputFile(path)
    window = f.header()["dataWindow"]
    w, h = window.max.x - window.min.x + 1, window.max.y - window.min.y + 1
    pixel = Imath.PixelType(Imath.PixelType.FLOAT)
    return np.stack([np.frombuffer(f.channel(c, pixel), np.float32).reshape(h, w) for c in "RGB"], -1).astype(np.float64)


def isd(*args):
    subprocess.run([ISD, *args], check=True, capture_output=True, text=True)


def scenes():
    yield "default", [], None
    if not os.path.isdir(SHARED):
        print(f"{SHARED} is absent: the default scene only", file=sys.stderr)
        return
    for name, scene, env in [("PicaPicaRobot + studio_small_03", "scenes/PicaPicaRobot/scene.gltf", "envmaps/studio_small_03_1k.hdr"),
                             ("Suzanne + venice_sunset", "scenes/Suzanne/suzi.glb", "envmaps/venice_sunset_1k.hdr"),
                             ("teapot + st_fagans_interior", "scenes/teapot/teapot.gltf", "envmaps/st_fagans_interior_1k.hdr")]:
        yield name, ["--scene", os.path.join(SHARED, scene), "--env", os.path.join(SHARED, env)], os.path.join(SHARED, env)


class EquirectLookup:
    """Bilinear lookups in an equirect image (docs/conventions.md: u = 0.5 + atan2(x, -z)/2pi, v = acos(y)/pi)."""

    def __init__(self, image):
        self.image = image
        self.h, self.w = image.shape[:2]

    def __call__(self, d):
        d = d / np.linalg.norm(d, axis=-1, keepdims=True)
        x = (0.5 + np.arctan2(d[..., 0], -d[..., 2]) / (2 * np.pi)) * self.w - 0.5
        y = np.arccos(np.clip(d[..., 1], -1, 1)) / np.pi * self.h - 0.5
        x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
        fx, fy = (x - x0)[..., None], (y - y0)[..., None]

        def texel(xx, yy):
            return self.image[np.clip(yy, 0, self.h - 1), xx % self.w]
        top = texel(x0, y0) * (1 - fx) + texel(x0 + 1, y0) * fx
        bottom = texel(x0, y0 + 1) * (1 - fx) + texel(x0 + 1, y0 + 1) * fx
        return top * (1 - fy) + bottom * fy


def gaussian_integral(lookup, r0, t0, b0, covariance, mean):
    """E_L integrated against the Gaussian (mean, covariance) on the tangent plane (t0, b0) of r0."""
    nodes, weights = np.polynomial.hermite_e.hermegauss(7)
    weights = weights / weights.sum()
    variances, axes = np.linalg.eigh(covariance)
    widths = np.sqrt(np.maximum(variances, 0.0))
    total = 0.0
    for a, wa in zip(nodes, weights):
        for c, wc in zip(nodes, weights):
            offset = mean + axes[..., :, 0] * (a * widths[:, 0:1]) + axes[..., :, 1] * (c * widths[:, 1:2])
            angle = np.linalg.norm(offset, axis=-1, keepdims=True)
            unit = offset / np.maximum(angle, 1e-12)
            direction = np.cos(angle) * r0 + np.sin(angle) * (unit[:, 0:1] * t0 + unit[:, 1:2] * b0)
            total = total + wa * wc * lookup(direction)
    return total


def square_integral(lookup, r0, t0, b0, centre, a, b, n=8):
    """E_L over the parallelogram centre + a x + b y, x, y in [-1/2, 1/2] (tangent-plane offsets)."""
    nodes, weights = np.polynomial.legendre.leggauss(n)
    nodes, weights = nodes / 2, weights / weights.sum()
    total = 0.0
    for x, wx in zip(nodes, weights):
        for y, wy in zip(nodes, weights):
            offset = centre + a * x + b * y
            angle = np.linalg.norm(offset, axis=-1, keepdims=True)
            unit = offset / np.maximum(angle, 1e-12)
            total = total + wx * wy * lookup(np.cos(angle) * r0 + np.sin(angle) * (unit[:, 0:1] * t0 + unit[:, 1:2] * b0))
    return total


def outer(u):
    return np.einsum("ni,nj->nij", u, u)


def beyond_one_gaussian(lookup, r0, t0, b0, tangent, fine_block):
    """The three kernels beyond one Gaussian (module docstring); tangent: n x 16 x 2 sub-pixel offsets."""
    offsets = (np.arange(4) + 0.5) / 4 - 0.5
    px, py = np.tile(offsets, 4), np.repeat(offsets, 4)
    fit_linear = np.einsum("ij,njk->nik", np.linalg.pinv(np.stack([np.ones(16), px, py], 1)), tangent)
    box = square_integral(lookup, r0, t0, b0, fit_linear[:, 0], fit_linear[:, 1], fit_linear[:, 2])

    mixture = 0.0
    for j in (2, 3):  # the fine samples inside the pixel sit at (2, 2)..(3, 3) of the 6x6 block
        for i in (2, 3):
            c = fine_block[:, j, i]
            dx, dy = (fine_block[:, j, i + 1] - fine_block[:, j, i - 1]) / 2, (fine_block[:, j + 1, i] - fine_block[:, j - 1, i]) / 2
            second = fine_block[:, j, i + 1] + fine_block[:, j, i - 1] + fine_block[:, j + 1, i] + fine_block[:, j - 1, i] - 4 * c
            mixture = mixture + gaussian_integral(lookup, r0, t0, b0, (outer(dx) + outer(dy)) / 12, c + second / 24) / 4

    q = np.einsum("ij,njk->nik", np.linalg.pinv(np.stack([np.ones(16), px, py, px * px, px * py, py * py], 1)), tangent)
    quadratic = 0.0
    for x in (-0.25, 0.25):
        for y in (-0.25, 0.25):
            centre = q[:, 0] + q[:, 1] * x + q[:, 2] * y + q[:, 3] * x * x + q[:, 4] * x * y + q[:, 5] * y * y
            centre = centre + (q[:, 3] + q[:, 5]) / 48  # the quarter box's mean of the square terms
            dx, dy = (q[:, 1] + 2 * q[:, 3] * x + q[:, 4] * y) / 2, (q[:, 2] + q[:, 4] * x + 2 * q[:, 5] * y) / 2
            quadratic = quadratic + gaussian_integral(lookup, r0, t0, b0, (outer(dx) + outer(dy)) / 12, centre) / 4
    return box, mixture, quadratic


def bound(out, name, scene_args, env_path, index):
    tag = os.path.join(out, f"s{index}_")
    print(f"scene {index + 1}: {name}: rendering", file=sys.stderr, flush=True)
    size = ["--width", str(WIDTH), "--height", str(HEIGHT)]
    for label, method in [("ref", ["--method", "ssaa", "--ssaa", "16"]), ("ssaa2", ["--method", "ssaa", "--ssaa", "2"]),
                          ("ssaa4", ["--method", "ssaa", "--ssaa", "4"]), ("none", ["--method", "none"])]:
        isd("render", *scene_args, *method, *size, "--out", tag + label + ".exr")
    isd("render", *scene_args, "--method", "isd", "--adaptive", "off", *size, "--aov", tag + "aov", "--out", tag + "isd.exr")
    isd("render", *scene_args, "--method", "isd", "--adaptive", "off", "--width", str(4 * WIDTH), "--height",
        str(4 * HEIGHT), "--aov", tag + "aov4", "--out", tag + "isd4.exr")
    isd("render", *scene_args, "--method", "isd", "--adaptive", "off", "--width", str(2 * WIDTH), "--height",
        str(2 * HEIGHT), "--aov", tag + "aov2", "--out", tag + "isd2.exr")
    env_args = ["--env", env_path] if env_path else []
    if not env_path:
        isd("make-assets", "--out-dir", tag + "assets")
        env_args = ["--env", os.path.join(tag + "assets", "default_env.exr")]
    isd("sh", "project", *env_args, "--lmax", str(LMAX), "--out", tag + "coeffs.json")
    isd("sh", "reconstruct", "--coeffs", tag + "coeffs.json", "--width", "2048", "--height", "1024", "--out", tag + "EL.exr")
    print(f"scene {index + 1}: {name}: integrating", file=sys.stderr, flush=True)

    r = read_exr(tag + "aov/reflected.exr")
    t = read_exr(tag + "aov/major_axis.exr")
    samples = read_exr(tag + "aov4/reflected.exr").reshape(HEIGHT, 4, WIDTH, 4, 3).transpose(0, 2, 1, 3, 4)
    samples = samples.reshape(HEIGHT, WIDTH, 16, 3)
    fine = np.pad(read_exr(tag + "aov2/reflected.exr"), ((2, 2), (2, 2), (0, 0)))
    mask = (read_exr(tag + "aov/interior_mirror.exr")[..., 0] > 0.5) & (np.abs(samples).sum(-1) > 0).all(-1)
    ys, xs = np.nonzero(mask)
    # The 6x6 fine samples around each pixel (fine 2x-2 .. 2x+3); pixels missing one are left out.
    fine_block = np.stack([fine[2 * ys + j, 2 * xs + i] for j in range(6) for i in range(6)], 1).reshape(-1, 6, 6, 3)
    complete = (np.abs(fine_block).sum(-1) > 0).all((1, 2))
    ys, xs, fine_block = ys[complete], xs[complete], fine_block[complete]
    r0 = r[ys, xs]
    t0 = t[ys, xs] - (t[ys, xs] * r0).sum(-1, keepdims=True) * r0
    t0 /= np.linalg.norm(t0, axis=-1, keepdims=True)
    b0 = np.cross(r0, t0)
    s = samples[ys, xs]
    tangent = np.stack([(s * t0[:, None]).sum(-1), (s * b0[:, None]).sum(-1)], -1)
    mean = tangent.mean(1)
    centred = tangent - mean[:, None]
    covariance = np.einsum("nki,nkj->nij", centred, centred) / 15.0  # 16 midpoint samples: box variance x 16/15

    lookup = EquirectLookup(read_exr(tag + "EL.exr"))
    images = {label: read_exr(tag + label + ".exr")[ys, xs] for label in ("ref", "none", "isd", "ssaa2", "ssaa4")}
    centre_lookup = lookup(r0)
    tint = np.where(centre_lookup > 1e-3, images["none"] / np.maximum(centre_lookup, 1e-3), 0.0)
    images["gaussian"] = tint * gaussian_integral(lookup, r0, t0, b0, covariance, mean)
    fine_tangent = np.stack([(fine_block * t0[:, None, None]).sum(-1), (fine_block * b0[:, None, None]).sum(-1)], -1)
    box, mixture, quadratic = beyond_one_gaussian(lookup, r0, t0, b0, tangent, fine_tangent)
    images["box"], images["mixture"], images["quadratic"] = tint * box, tint * mixture, tint * quadratic
    isd_mean, isd_covariance = isd_kernel(tag + "aov/", ys, xs, r0, t0, b0)
    centre_diagnostics(name, tangent, isd_mean)
    images["true_centre"] = tint * gaussian_integral(lookup, r0, t0, b0, isd_covariance, mean)
    images["true_covariance"] = tint * gaussian_integral(lookup, r0, t0, b0, covariance, isd_mean)
    rmse = {label: float(np.sqrt(((images[label] - images["ref"]) ** 2).mean())) for label in images if label != "ref"}
    print(f"| {name} | {len(ys)} | {rmse['none']:.5f} | {rmse['isd']:.5f} | {rmse['gaussian']:.5f} | "
          f"{rmse['box']:.5f} | {rmse['mixture']:.5f} | {rmse['quadratic']:.5f} | "
          f"{rmse['true_centre']:.5f} | {rmse['true_covariance']:.5f} | {rmse['ssaa2']:.5f} | {rmse['ssaa4']:.5f} |",
          flush=True)
    squared = ((images["gaussian"] - images["ref"]) ** 2).sum(-1)
    wide = np.sqrt(np.linalg.eigvalsh(covariance)[:, 1]) > 0.1
    print(f"{name}: footprints above 0.1 rad: {wide.sum()} pixels, {squared[wide].sum() / squared.sum():.0%} of the "
          f"true-moment Gaussian's squared error", file=sys.stderr, flush=True)
    return rmse


def centre_diagnostics(name, tangent, isd_mean):
    """ISD's centre against the mean of the 16 sub-pixel directions: its RMS, the one sub-pixel
    shift that would explain it best, and the share of it held where r bends inside the pixel."""
    offsets = (np.arange(4) + 0.5) / 4 - 0.5
    design = np.stack([np.ones(16), np.tile(offsets, 4), np.repeat(offsets, 4)], 1)
    fit = np.einsum("ij,njk->nik", np.linalg.pinv(design), tangent)
    error = isd_mean - tangent.mean(1)
    # A centre shifted by (a, b) pixels would be off by a dr/dx + b dr/dy in every pixel.
    slopes = np.concatenate([np.stack([fit[:, 1, c], fit[:, 2, c]], 1) for c in (0, 1)])
    shift = np.linalg.lstsq(slopes, np.concatenate([error[:, 0], error[:, 1]]), rcond=None)[0]
    bend = np.sqrt(((tangent - np.einsum("ij,njk->nik", design, fit)) ** 2).sum(-1).mean(-1))
    squared = (error ** 2).sum(-1)
    most_bent = np.argsort(-bend)[: len(bend) // 10]
    print(f"{name}: ISD's centre against the sub-pixel mean: RMS {np.sqrt(squared.mean()):.5f} rad, best-fitting "
          f"sub-pixel shift ({shift[0]:+.5f}, {shift[1]:+.5f}) px; the 10 % of pixels where r bends most inside "
          f"the pixel (off its linear fit) hold {squared[most_bent].sum() / squared.sum():.0%} of its squared error",
          file=sys.stderr, flush=True)


def isd_kernel(aov, ys, xs, r0, t0, b0):
    """ISD's own kernel from its AOVs, on the tangent plane (t0, b0) of r0: the centre as an
    azimuthal-equidistant offset, and the covariance sigma_major^2 t t^T + sigma_minor^2 b b^T."""
    centre = read_exr(aov + "kernel_centre.exr")[ys, xs]
    centre /= np.linalg.norm(centre, axis=-1, keepdims=True)
    angle = np.arccos(np.clip((centre * r0).sum(-1), -1.0, 1.0))[:, None]
    away = centre - (centre * r0).sum(-1, keepdims=True) * r0
    away /= np.maximum(np.linalg.norm(away, axis=-1, keepdims=True), 1e-12)
    mean = angle * np.stack([(away * t0).sum(-1), (away * b0).sum(-1)], -1)
    major = read_exr(aov + "major_axis.exr")[ys, xs]
    axis = np.stack([(major * t0).sum(-1), (major * b0).sum(-1)], -1)
    axis /= np.maximum(np.linalg.norm(axis, axis=-1, keepdims=True), 1e-12)
    minor_axis = np.stack([-axis[:, 1], axis[:, 0]], -1)
    sigmas = read_exr(aov + "sigmas.exr")[ys, xs]
    return mean, sigmas[:, 0, None, None] ** 2 * outer(axis) + sigmas[:, 1, None, None] ** 2 * outer(minor_axis)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out-dir", default=os.path.join(ROOT, "out", "footprint_bound"))
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    print("| scene | interior px | none | ISD (plain) | Gaussian of the true moments | box of the fitted J | "
          "4 Gaussians, 2x data | 4 kernels of a biquadratic | true centre, ISD's covariance | "
          "ISD's centre, true covariance | SSAA 2x2 | SSAA 4x4 |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for i, (name, scene_args, env) in enumerate(scenes()):
        bound(args.out_dir, name, scene_args, env, i)
    return 0


if __name__ == "__main__":
    sys.exit(main())
