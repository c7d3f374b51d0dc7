#!/usr/bin/env python3
"""Accuracy and time of ISD against the supersampling ladder (issue 4), regenerating docs/results.md.

Drives build/isd: renders every method per scene, takes the median frame time that `isd render
--frames N` prints, errors against the 16x16 reference from `isd metrics` (RMSE linear, PSNR after
the fixed tonemap) and mean FLIP (NVIDIA flip-evaluator, LDR, on the tonemapped PNGs), over all
pixels and over interior mirror pixels (mask from ISD's AOV). Every method uses --env-mode sh: the
same windowed E_15. Run: build/bench-venv/bin/python bench/issue4_report.py  (see README).
"""
import argparse
import datetime
import json
import os
import re
import subprocess
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import flip_evaluator

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ISD = os.path.join(ROOT, "build", "isd")
OUT = os.path.join(ROOT, "out", "bench4")
DOCS = os.path.join(ROOT, "docs")
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "assets")

# (label, frames) per method; the reference is last so everything else can be compared to it.
METHODS = [("none", ["--method", "none"], 5), ("ssaa2", ["--method", "ssaa", "--ssaa", "2"], 5),
           ("ssaa4", ["--method", "ssaa", "--ssaa", "4"], 3), ("ssaa8", ["--method", "ssaa", "--ssaa", "8"], 1),
           ("isd15", ["--method", "isd", "--lmax", "15"], 5)]
REFERENCE = ("ssaa16", ["--method", "ssaa", "--ssaa", "16"], 1)
CONVERGENCE = ("ssaa32", ["--method", "ssaa", "--ssaa", "32"], 1)


def scenes(quick):
    yield "default", [], True
    if quick or not os.path.isdir(SHARED):
        return
    for name, scene, env in [("PicaPicaRobot + studio_small_03", "scenes/PicaPicaRobot/scene.gltf", "envmaps/studio_small_03_1k.hdr"),
                             ("Suzanne + venice_sunset", "scenes/Suzanne/suzi.glb", "envmaps/venice_sunset_1k.hdr"),
                             ("teapot + st_fagans_interior", "scenes/teapot/teapot.gltf", "envmaps/st_fagans_interior_1k.hdr")]:
        yield name, ["--scene", os.path.join(SHARED, scene), "--env", os.path.join(SHARED, env)], False


def render(tag, scene_args, method_args, frames, width, height, extra=()):
    exr, png = os.path.join(OUT, tag + ".exr"), os.path.join(OUT, tag + ".png")
    cmd = [ISD, "render", *scene_args, *method_args, "--width", str(width), "--height", str(height), "--out", exr,
           "--png", png, "--frames", str(frames), *extra]
    print("  " + tag, flush=True)
    text = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    ms = float(re.search(r"frame ([0-9.]+) ms", text).group(1))
    return exr, png, ms, text


def metrics(reference_exr, exr, mask_exr):
    out = subprocess.run([ISD, "metrics", "--reference", reference_exr, "--image", exr, "--mask", mask_exr],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def flip(reference_png, png, mask):
    error_map, mean, _ = flip_evaluator.evaluate(reference_png, png, "LDR", applyMagma=False)
    error_map = np.squeeze(error_map)
    return float(mean), float(error_map[mask].mean()), error_map


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="default scene only, 320x240")
    parser.add_argument("--default-only", action="store_true", help="default scene only, full size")
    args = parser.parse_args()
    width, height = (320, 240) if args.quick else (640, 480)
    os.makedirs(OUT, exist_ok=True)
    os.makedirs(os.path.join(DOCS, "images"), exist_ok=True)
    device = "?"
    results = []
    for index, (name, scene_args, is_default) in enumerate(scenes(args.quick or args.default_only)):
        print(f"scene {index + 1}: {name}", flush=True)
        prefix = f"s{index}_"
        ref_exr, ref_png, ref_ms, text = render(prefix + REFERENCE[0], scene_args, REFERENCE[1], REFERENCE[2], width, height)
        device = re.search(r"Vulkan device: (.*)", text).group(1)
        isd_exr, isd_png, isd_ms, isd_text = render(prefix + "isd_aov", scene_args, METHODS[-1][1], 1, width, height,
                                                    ["--aov", os.path.join(OUT, prefix + "aov")])
        mask_exr = os.path.join(OUT, prefix + "aov", "interior_mirror.exr")
        mask = mpimg.imread(os.path.join(OUT, prefix + "aov", "interior_mirror.png"))[..., 0] > 0.5
        rows = []
        ladder = METHODS + ([CONVERGENCE] if is_default and not (args.quick or args.default_only) else [])
        for label, method_args, frames in ladder:
            exr, png, ms, text = render(prefix + label, scene_args, method_args, frames, width, height)
            m = metrics(ref_exr, exr, mask_exr)
            flip_all, flip_mask, error_map = flip(ref_png, png, mask)
            rows.append(dict(method=label, ms=ms, flip=flip_all, flip_mask=flip_mask, **m))
            if label == "isd15":
                paths = re.search(r"ISD paths: (.*)", text).group(1)
                mpimg.imsave(os.path.join(DOCS, "images", f"{prefix}isd_flip_error.png"), error_map, cmap="magma",
                             vmin=0, vmax=1)
        results.append(dict(name=name, reference_ms=ref_ms, rows=rows, prefix=prefix, paths=paths,
                            mask_pixels=int(mask.sum())))
        crops(prefix, [label for label, _, _ in METHODS] + [REFERENCE[0]], width, height)
    write_report(results, device, width, height, args.quick)


def crops(prefix, labels, width, height):
    """A grid of zoomed crops (rows: regions, columns: methods)."""
    images = {label: mpimg.imread(os.path.join(OUT, prefix + label + ".png")) for label in labels}
    regions = [(0.05, 0.55), (0.40, 0.30), (0.62, 0.45)]  # (x, y) fractions of the top-left corner
    cw, ch = width // 8, height // 8
    fig, axes = plt.subplots(len(regions), len(labels), figsize=(2 * len(labels), 1.6 * len(regions)))
    for r, (fx, fy) in enumerate(regions):
        x0, y0 = int(fx * width), int(fy * height)
        for c, label in enumerate(labels):
            ax = axes[r][c]
            ax.imshow(images[label][y0:y0 + ch, x0:x0 + cw], interpolation="nearest")
            ax.set_xticks([]), ax.set_yticks([])
            if r == 0:
                ax.set_title(label, fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(DOCS, "images", prefix + "crops.png"), dpi=80)
    plt.close(fig)
    mpimg.imsave(os.path.join(DOCS, "images", prefix + "reference.png"), images[labels[-1]])


def write_report(results, device, width, height, quick):
    lines = ["# Results: ISD against the supersampling ladder", "",
             f"Generated by `bench/issue4_report.py` on {datetime.date.today()} at {width}x{height}, device "
             f"**{device}** (a CPU Vulkan driver on a shared 2-core machine: absolute times are CPU times; "
             "same-run ratios are the figures to read). Every method sees the same Hann-windowed E_15 "
             "(`--env-mode sh`), so the comparison isolates filtering. Errors are against SSAA 16x16 (box "
             "filter); *mirror* columns are interior mirror pixels (pixel and its 8 neighbours on the same "
             "mirror surface). FLIP is NVIDIA's LDR-FLIP (flip-evaluator 1.7, 67 ppd) on the tonemapped PNGs; "
             "RMSE is linear HDR; PSNR is after the fixed tonemap. Times are medians of several frames "
             "(1 frame for SSAA 8x8 and above).", ""]
    for result in results:
        ref = result["reference_ms"]
        lines += [f"## {result['name']}", "", f"SSAA 16x16 reference: {ref:.0f} ms. Interior mirror pixels: "
                  f"{result['mask_pixels']}. ISD paths: {result['paths']}.", "",
                  "| method | frame ms | / SSAA16 time | RMSE all | RMSE mirror | PSNR all dB | PSNR mirror dB | FLIP all | FLIP mirror |",
                  "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for row in result["rows"]:
            lines.append(f"| {row['method']} | {row['ms']:.1f} | {row['ms'] / ref:.3f} | {row['rmse_linear']:.5f} | "
                         f"{row['rmse_linear_mask']:.5f} | {row['psnr_tonemapped']:.2f} | {row['psnr_tonemapped_mask']:.2f} | "
                         f"{row['flip']:.4f} | {row['flip_mask']:.4f} |")
        lines += ["", f"![crops]({'images/' + result['prefix'] + 'crops.png'})", "",
                  f"Where ISD's error is largest (LDR-FLIP of ISD against the reference, black 0 to yellow 1):", "",
                  f"![isd error]({'images/' + result['prefix'] + 'isd_flip_error.png'})", ""]
    lines += open(os.path.join(DOCS, "results_notes.md")).read().splitlines()
    with open(os.path.join(DOCS, "results.md"), "w") as out:
        out.write("\n".join(lines) + "\n")
    with open(os.path.join(OUT, "results.json"), "w") as out:
        json.dump(dict(device=device, width=width, height=height, results=results), out, indent=1)
    print("wrote docs/results.md and out/bench4/results.json")


if __name__ == "__main__":
    sys.exit(main())
