#!/usr/bin/env python3
"""Which half of the full-frequency hybrid carries its error? An offline check on the benchmark's
own renders (docs/results_notes.md, session 19).

The hybrid is ISD of E_L plus the footprint-filtered residual E - E_L, and the reference, SSAA
16x16 of E, splits the same way: SSAA 16x16 of E_L (the `--env-mode sh` reference) plus the rest.
SH-only ISD in `sh` mode is the hybrid's E_L half, so for each benchmark scene this composes:
- *ideal E_L*: the hybrid with its E_L half swapped for the reference's
  (hybrid - ISD_sh + SSAA16_sh), which leaves only the residual half's error;
- *ideal residual*: ISD_sh + (SSAA16_full - SSAA16_sh), which leaves only the E_L half's error;
and prints RMSE (linear) and mean FLIP (LDR-FLIP of the tonemapped images, flip-evaluator, as the
benchmark) over all pixels and interior mirror pixels, for the 1x and the 2x hybrid and SSAA 4x4.
Since session 19 the hybrid's small footprints (adaptive ISD's delta and cubature paths) take E
itself through the residual's taps, so there the hybrid holds no E_L half to swap: the *ideal E_L*
rows then mix two methods and say little; the *ideal residual* rows do not read the hybrid.
The tonemap is core/tonemap.h's (1 - exp(-c), sRGB, 8 bits; checked here against the
benchmark's PNG of the reference to within one code value).

Run after bench/benchmark.py (it reads out/bench): build/bench-venv/bin/python bench/hybrid_split.py
"""
import os
import sys
import tempfile

import numpy as np
import OpenEXR
import flip_evaluator
from PIL import Image

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "out", "bench")
SCENES = ["default", "PicaPica + studio_small_03", "Suzanne + venice_sunset", "teapot + st_fagans_interior"]


def load(path):
    channels = OpenEXR.File(path).channels()
    return next(iter(channels.values())).pixels[..., :3].astype(np.float64)


def tonemap(linear):
    x = 1.0 - np.exp(-np.maximum(linear, 0.0))
    srgb = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1.0 / 2.4) - 0.055)
    return np.clip(np.round(srgb * 255.0), 0, 255).astype(np.uint8)


def errors(image, reference, mask, folder):
    """(RMSE all, RMSE interior, FLIP all, FLIP interior)."""
    paths = [os.path.join(folder, name) for name in ("reference.png", "test.png")]
    Image.fromarray(tonemap(reference)).save(paths[0])
    Image.fromarray(tonemap(image)).save(paths[1])
    flip, mean, _ = flip_evaluator.evaluate(paths[0], paths[1], "LDR", applyMagma=False)
    flip = np.squeeze(flip)
    squared = ((image - reference) ** 2).mean(-1)
    return np.sqrt(squared.mean()), np.sqrt(squared[mask].mean()), mean, flip[mask].mean()


def main():
    if not os.path.exists(os.path.join(OUT, "full0_isd15.exr")):
        print(f"needs the benchmark's renders in {OUT} (run bench/benchmark.py first)")
        return 1
    print("| scene | render | RMSE all | RMSE interior | FLIP all | FLIP interior |")
    print("|---|---|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as folder:
        for i, scene in enumerate(SCENES):
            if not os.path.exists(os.path.join(OUT, f"full{i}_isd15.exr")):
                continue
            reference = load(os.path.join(OUT, f"full{i}_ssaa16.exr"))
            shipped = np.array(Image.open(os.path.join(OUT, f"full{i}_ssaa16.png")))[..., :3]
            if np.abs(shipped.astype(int) - tonemap(reference).astype(int)).max() > 1:
                print(f"{scene}: this tonemap does not match the benchmark's PNG; not comparable")
                return 1
            sh_reference = load(os.path.join(OUT, f"sh{i}_ssaa16.exr"))
            mask = next(iter(OpenEXR.File(os.path.join(OUT, f"full{i}_aov", "interior_mirror.exr"))
                             .channels().values())).pixels
            mask = (mask[..., 0] if mask.ndim == 3 else mask) > 0.5
            rows = []
            for tag, name in (("1x", "isd15"), ("2x", "isd15-2x")):
                hybrid = load(os.path.join(OUT, f"full{i}_{name}.exr"))
                sh_isd = load(os.path.join(OUT, f"sh{i}_{name}.exr"))
                rows += [(f"{tag} hybrid", hybrid),
                         (f"{tag}, ideal E_L", hybrid - sh_isd + sh_reference),
                         (f"{tag}, ideal residual", sh_isd + reference - sh_reference)]
            rows.append(("SSAA 4x4", load(os.path.join(OUT, f"full{i}_ssaa4.exr"))))
            for label, image in rows:
                e = errors(image, reference, mask, folder)
                print(f"| {scene} | {label} | {e[0]:.4f} | {e[1]:.4f} | {e[2]:.4f} | {e[3]:.4f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
