#!/usr/bin/env python3
"""Run time against error for every antialiasing method, regenerating docs/results.md.

Drives build/isd: renders every method per scene, takes the median frame time that `isd render
--frames N` prints, errors against the 16x16 reference from `isd metrics` (RMSE linear, PSNR after
the fixed tonemap) and mean FLIP (NVIDIA flip-evaluator, LDR, on the tonemapped PNGs), over all
pixels and over interior mirror pixels (mask from ISD's AOV). `--env-mode sh` (default) gives every
method the same windowed E_15, isolating filtering; `--env-mode full` compares none/FXAA/SSAA on
the full envmap against the full-envmap reference. Writes docs/results.md, docs/images/*, and
out/bench/results.{json,csv}. Run: build/bench-venv/bin/python bench/benchmark.py [--quick]
(see README); --quick (default scene, 240x180, few methods) is CI's smoke test.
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

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_write import atomic_imsave, atomic_open, atomic_savefig  # noqa: E402  (bench/atomic_write.py)
import extra_tables  # noqa: E402  (bench/extra_tables.py)
import lmax_choice  # noqa: E402  (bench/lmax_choice.py)
import second_resolution  # noqa: E402  (bench/second_resolution.py)
import throughput  # noqa: E402  (bench/throughput.py)
try:
    import flip_evaluator
except ImportError:  # CI's smoke run without the PyPI package: FLIP columns are left empty
    flip_evaluator = None

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ISD = os.path.join(ROOT, "build", "isd")
OUT = os.path.join(ROOT, "out", "bench")
DOCS = os.path.join(ROOT, "docs")
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "assets")

# (label, frames) per method; the reference is last so everything else can be compared to it.
METHODS = [("none", ["--method", "none"], 5),
           ("fxaa12", ["--method", "fxaa", "--fxaa-preset", "12"], 5),
           ("fxaa39", ["--method", "fxaa", "--fxaa-preset", "39"], 5),
           ("cubemap", ["--method", "cubemap"], 5),
           ("ssaa2", ["--method", "ssaa", "--ssaa", "2"], 5),
           ("ssaa4", ["--method", "ssaa", "--ssaa", "4"], 3), ("ssaa8", ["--method", "ssaa", "--ssaa", "8"], 1),
           ("isd15+fxaa12", ["--method", "isd+fxaa", "--lmax", "15"], 5),
           ("isd15-plain", ["--method", "isd", "--lmax", "15", "--adaptive", "off"], 5),
           ("isd15-bands", ["--method", "isd", "--lmax", "15", "--adaptive", "bands"], 5),
           ("isd15-sh", ["--method", "isd", "--lmax", "15", "--env-mode", "sh"], 5),
           ("isd15", ["--method", "isd", "--lmax", "15"], 5),
           ("isd15-2x", ["--method", "isd", "--lmax", "15", "--footprint", "2x"], 5)]
# In --env-mode full, isd is the hybrid (ISD of E_L + the filtered residual) and isd15-sh is SH-only
# ISD judged against the full-frequency reference; the bands-only variant is an sh-mode row.
SH_ONLY = {"isd15-bands"}
FULL_ONLY = {"isd15-sh"}
QUICK_METHODS = ["none", "fxaa12", "cubemap", "ssaa2", "ssaa4", "isd15-plain", "isd15"]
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


def gbuffer_timestamp_ms(text):
    """The G-buffer render passes' time by Vulkan timestamps (summed over SSAA samples) from `isd render`'s log."""
    found = re.search(r"Vulkan timestamps ([0-9.]+)\]", text) or re.search(r"G-buffer passes ([0-9.]+) ms by Vulkan", text)
    return float(found.group(1)) if found else float("nan")


def metrics(reference_exr, exr, mask_exr):
    out = subprocess.run([ISD, "metrics", "--reference", reference_exr, "--image", exr, "--mask", mask_exr],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def flip(reference_png, png, mask):
    if flip_evaluator is None:
        return float("nan"), float("nan"), None
    error_map, mean, _ = flip_evaluator.evaluate(reference_png, png, "LDR", applyMagma=False)
    error_map = np.squeeze(error_map)
    return float(mean), float(error_map[mask].mean()), error_map


def pareto(rows, key):
    """Labels of the rows no other row beats on both time and error (`key`, lower is better)."""
    front = []
    for row in rows:
        dominated = any(o["ms"] <= row["ms"] and o[key] <= row[key] and (o["ms"] < row["ms"] or o[key] < row[key])
                        for o in rows if o is not row)
        if not dominated:
            front.append(row["method"])
    return front


def run_scene(index, name, scene_args, is_default, env_mode, width, height, methods, convergence, with_degrees=False,
              tag="", images=True):
    """Every method of `methods` on one scene against its SSAA 16x16; `tag` prefixes the files under out/bench,
    and `images` writes the crops and ISD's error map into docs/images."""
    print(f"scene {index + 1}: {name} (--env-mode {env_mode})", flush=True)
    prefix = f"{tag}{env_mode}{index}_"
    mode_args = ["--env-mode", env_mode]
    ref_exr, ref_png, ref_ms, text = render(prefix + REFERENCE[0], scene_args + mode_args, REFERENCE[1], REFERENCE[2],
                                            width, height)
    device = re.search(r"Vulkan device: (.*)", text).group(1)
    # The interior-mirror mask comes from ISD's AOV (the G-buffer is the same in both env modes).
    render(prefix + "isd_aov", scene_args, ["--method", "isd", "--lmax", "15"], 1, width, height,
           ["--aov", os.path.join(OUT, prefix + "aov")])
    mask_exr = os.path.join(OUT, prefix + "aov", "interior_mirror.exr")
    mask = mpimg.imread(os.path.join(OUT, prefix + "aov", "interior_mirror.png"))[..., 0] > 0.5
    rows, paths = [], {}
    ladder = [m for m in methods if m[0] not in (FULL_ONLY if env_mode == "sh" else SH_ONLY)]
    if convergence:
        ladder = ladder + [CONVERGENCE]
    for label, method_args, frames in ladder:
        own_mode = "--env-mode" in method_args  # the row names its own mode (isd15-sh)
        exr, png, ms, text = render(prefix + label, scene_args + ([] if own_mode else mode_args), method_args, frames,
                                    width, height)
        m = metrics(ref_exr, exr, mask_exr)
        flip_all, flip_mask, error_map = flip(ref_png, png, mask)
        rows.append(dict(method=label, ms=ms, gbuffer_timestamp_ms=gbuffer_timestamp_ms(text), flip=flip_all,
                         flip_mask=flip_mask, **m))
        if label.startswith("isd15"):
            paths[label] = re.search(r"ISD paths: (.*)", text).group(1)
        if label == "isd15" and images:
            if error_map is not None:
                atomic_imsave(os.path.join(DOCS, "images", f"{prefix}isd_flip_error.png"), error_map, cmap="magma",
                             vmin=0, vmax=1)
    labels = [label for label, _, _ in ladder if label != CONVERGENCE[0]] + [REFERENCE[0]]
    if images:
        crops(prefix, labels, width, height)
    comparable = [r for r in rows if r["method"] != CONVERGENCE[0]]
    degrees = (extra_tables.run_degrees(render, metrics, prefix, scene_args, width, height, mask_exr)
               if env_mode == "sh" and with_degrees else {})
    return dict(name=name, env_mode=env_mode, reference_ms=ref_ms, rows=rows, prefix=prefix, paths=paths, degrees=degrees,
                mask_pixels=int(mask.sum()), device=device,
                pareto_rmse=pareto(comparable, "rmse_linear_mask"), pareto_flip=pareto(comparable, "flip_mask"))


def plot(results, quick, name="time_vs_error"):
    """Log time against error per scene: the SSAA ladder as a curve, other methods as points."""
    columns = min(4, len(results))
    rows_count = (len(results) + columns - 1) // columns
    fig, axes = plt.subplots(rows_count, columns, figsize=(4.2 * columns, 3.6 * rows_count), squeeze=False)
    for ax in axes.flat[len(results):]:
        ax.axis("off")
    for ax, result in zip(axes.flat, results):
        rows = [r for r in result["rows"] if r["method"] != CONVERGENCE[0]]
        key = "flip_mask" if not np.isnan(rows[0]["flip_mask"]) else "rmse_linear_mask"
        ladder = [r for r in rows if r["method"].startswith("ssaa")]
        ladder = [dict(method="ssaa1", ms=rows[0]["ms"], **{key: rows[0][key]})] + ladder  # none == ssaa 1x1
        ax.plot([r["ms"] for r in ladder], [r[key] for r in ladder], "o-", color="grey", label="SSAA NxN")
        for r in ladder:
            ax.annotate(r["method"].replace("ssaa", ""), (r["ms"], r[key]), fontsize=7)
        for r in rows:
            if not r["method"].startswith("ssaa"):
                # Adaptive ISD (the default isd) stands out; everything else is a square.
                style = dict(marker="*", markersize=11, color="black") if r["method"] == "isd15" else dict(marker="s")
                if r["method"] == "isd15-2x":  # the 2x-footprint variant: a black diamond beside the star
                    style = dict(marker="D", markersize=7, color="black", markerfacecolor="white")
                ax.plot(r["ms"], r[key], linestyle="none", label=r["method"], **style)
        ax.set_xscale("log")
        ax.set_xlabel("frame time (ms, log)")
        ax.set_ylabel("mean FLIP, interior mirror" if key == "flip_mask" else "RMSE, interior mirror")
        ax.set_title(f"{result['name']} ({result['env_mode']})", fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    atomic_savefig(fig, os.path.join(DOCS, "images", name + ("_quick" if quick else "") + ".png"), dpi=80)
    plt.close(fig)


TEMPORAL_METHODS = ["none", "fxaa12", "cubemap", "ssaa2", "ssaa4", "isd15-plain", "isd15", "isd15+fxaa12"]


def temporal_stability(frames, step_degrees, width, height, render_frames=True):
    """Flicker on a camera orbit of the default scene. Per method, on interior mirror pixels (both
    frames' masks, tonemapped): the mean frame-to-frame change, its ratio to the reference's, and
    the temporal error mean |(I_k - I_k-1) - (R_k - R_k-1)|: how far the method's frame-to-frame
    change is from the converged reference's, which is what aliasing adds as flicker."""
    print(f"temporal stability: {frames} frames, {step_degrees} degrees apart", flush=True)
    methods = {label: args for label, args, _ in METHODS if label in TEMPORAL_METHODS}
    methods[REFERENCE[0]] = REFERENCE[1]
    images, masks = {label: [] for label in methods}, []
    for k in range(frames):
        orbit = ["--orbit", str(k * step_degrees)]
        aov = os.path.join(OUT, f"orbit{k}_aov")
        if render_frames:
            render(f"orbit{k}_mask", orbit, ["--method", "isd", "--lmax", "15"], 1, width, height, ["--aov", aov])
        masks.append(mpimg.imread(os.path.join(aov, "interior_mirror.png"))[..., 0] > 0.5)
        for label, method_args in methods.items():
            png = os.path.join(OUT, f"orbit{k}_{label}.png")
            if render_frames:
                render(f"orbit{k}_{label}", orbit, method_args, 1, width, height)
            images[label].append(mpimg.imread(png)[..., :3].astype(np.float64))
    reference = images[REFERENCE[0]]
    result = {}
    for label, sequence in images.items():
        change, error = [], []
        for k in range(1, frames):
            both = masks[k] & masks[k - 1]
            delta = (sequence[k] - sequence[k - 1]).mean(-1)
            delta_ref = (reference[k] - reference[k - 1]).mean(-1)
            change.append(np.abs(delta)[both].mean())
            error.append(np.abs(delta - delta_ref)[both].mean())
        result[label] = dict(mean_change=float(np.mean(change)), temporal_error=float(np.mean(error)))
    for value in result.values():
        value["ratio"] = value["mean_change"] / result[REFERENCE[0]]["mean_change"]
    return result


def smoke_checks(results):
    """What the CI smoke run asserts: the ladder converges and ISD beats the plain lookup."""
    failures = []
    for result in results:
        by_method = {row["method"]: row for row in result["rows"]}
        ladder = [by_method[m]["rmse_linear_mask"] for m in ("none", "ssaa2", "ssaa4")]
        if not ladder[0] > ladder[1] > ladder[2]:
            failures.append(f"{result['env_mode']}: SSAA error does not fall along the ladder: {ladder}")
        if "isd15" in by_method and not by_method["isd15"]["rmse_linear_mask"] < by_method["none"]["rmse_linear_mask"]:
            failures.append(f"{result['env_mode']}: ISD's interior error is not below the plain lookup's")
        if "isd15-plain" in by_method and "isd15" in by_method:
            plain, adaptive = by_method["isd15-plain"], by_method["isd15"]
            if not adaptive["rmse_linear_mask"] <= 1.05 * plain["rmse_linear_mask"]:
                failures.append(f"{result['env_mode']}: adaptive ISD's interior RMSE is more than 5% above plain ISD's")
            # Work, not time: under CI's parallel ctest load a frame time can double at random
            # (this check flaked once at 91 against 116 ms); the report quotes the measured times.
            work = re.search(r"per mirror pixel [\d.]+ bands, ([\d.]+) directions \(plain ISD: \d+, (\d+)\)",
                             result["paths"].get("isd15", ""))
            if not work or not float(work.group(1)) < 0.5 * float(work.group(2)):
                failures.append(f"{result['env_mode']}: adaptive ISD does not evaluate under half of plain ISD's "
                                f"directions per mirror pixel ({work.group(0) if work else 'no path counts'})")
        for row in result["rows"]:  # a timestamp interval lies inside its fence-timed submission
            ts = row.get("gbuffer_timestamp_ms", float("nan"))
            if not np.isnan(ts) and not 0.0 < ts <= 1.01 * row["ms"] + 0.05:
                failures.append(f"{result['env_mode']} {row['method']}: G-buffer timestamps {ts} ms outside (0, frame {row['ms']} ms]")
    for failure in failures:
        print("FAILED: " + failure)
    print("benchmark smoke checks: " + ("failed" if failures else "passed"))
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="default scene only, 240x180, few methods (CI)")
    parser.add_argument("--default-only", action="store_true", help="default scene only, full size")
    parser.add_argument("--env-modes", default="sh,full", help="comma-separated: sh, full")
    parser.add_argument("--resolution", default="640x480", help="WxH of the full run (default 640x480)")
    parser.add_argument("--out-dir", help="write everything there instead of docs/ and out/bench (no report)")
    parser.add_argument("--report-only", action="store_true",
                        help="render nothing: rewrite docs/results.md and the plot from out/bench's last full run "
                             "(after editing docs/results_notes.md)")
    parser.add_argument("--throughput-only", action="store_true",
                        help="measure only the ISD pass against the FMA peak (interleaved rounds, a few minutes), then "
                             "rewrite docs/results.md from out/bench's last full run with it")
    parser.add_argument("--second-resolution-only", action="store_true",
                        help="render only the tables at the second resolution (%dx%d, about half an hour), then "
                             "rewrite docs/results.md from out/bench's last full run with them" % second_resolution.RESOLUTION)
    parser.add_argument("--hybrid-ratio-only", action="store_true",
                        help="measure only the hybrid-against-SH-only table (interleaved rounds, a few minutes), then "
                             "rewrite docs/results.md from out/bench's last full run with it")
    parser.add_argument("--lmax-only", action="store_true",
                        help="measure only which L suits the hybrid (the residual's share per envmap, the hybrid at "
                             "several L against the last full run's references; about 15 minutes), then rewrite "
                             "docs/results.md from out/bench's last full run with it")
    args = parser.parse_args()
    global DOCS, OUT
    if args.report_only:
        return report_from_last_run()
    if args.throughput_only:
        return rerun_part(lambda run: measure_throughput(run["width"], run["height"]), needs_shared=False)
    if args.hybrid_ratio_only:
        return rerun_part(lambda run: measure_hybrid_ratio(run["width"], run["height"]), needs_shared=True)
    if args.lmax_only:
        return rerun_part(lambda run: measure_lmax_choice(run["width"], run["height"]), needs_shared=True)
    if args.second_resolution_only:
        return rerun_part(lambda run: measure_second_resolution(args.env_modes.split(",")), needs_shared=False)
    width, height = (240, 180) if args.quick else tuple(int(v) for v in args.resolution.split("x"))
    if args.out_dir:
        OUT = DOCS = os.path.abspath(args.out_dir)
    if args.quick:  # the smoke run writes nothing into the source tree, nor over a full run's data
        OUT = DOCS = os.path.join(os.path.dirname(OUT), "bench-quick") if not args.out_dir else OUT
    methods = [m for m in METHODS if not args.quick or m[0] in QUICK_METHODS]
    os.makedirs(OUT, exist_ok=True)
    os.makedirs(os.path.join(DOCS, "images"), exist_ok=True)
    results = []
    for env_mode in args.env_modes.split(","):
        for index, (name, scene_args, is_default) in enumerate(scenes(args.quick or args.default_only)):
            # SSAA 32x32 shows whether the 16x16 reference has converged: on the default scene with
            # E_L, and on every scene with the full envmap, where small bright lights converge slowest.
            convergence = (is_default or env_mode == "full") and not (args.quick or args.default_only)
            results.append(run_scene(index, name, scene_args, is_default, env_mode, width, height, methods, convergence,
                                     with_degrees=not (args.quick or args.out_dir)))
    with atomic_open(os.path.join(OUT, "results.json")) as out:
        json.dump(dict(width=width, height=height, date=str(datetime.date.today()), results=results), out, indent=1)
    with atomic_open(os.path.join(OUT, "results.csv")) as out:
        out.write("scene,env_mode,method,frame_ms,gbuffer_timestamp_ms,rmse_all,rmse_mirror,psnr_all,psnr_mirror,flip_all,"
                  "flip_mirror\n")
        for r in results:
            for row in r["rows"]:
                out.write(f"{r['name']},{r['env_mode']},{row['method']},{row['ms']:.2f},{row['gbuffer_timestamp_ms']:.2f},"
                          f"{row['rmse_linear']:.6g},"
                          f"{row['rmse_linear_mask']:.6g},{row['psnr_tonemapped']:.4g},{row['psnr_tonemapped_mask']:.4g},"
                          f"{row['flip']:.5g},{row['flip_mask']:.5g}\n")
    plot(results, args.quick)
    precompute = None if args.quick or args.out_dir else precomputation_cold_warm(width, height)
    if precompute:
        with atomic_open(os.path.join(OUT, "precompute.json")) as out:
            json.dump(precompute, out, indent=1)
    pairs = None
    if not (args.quick or args.out_dir or args.default_only) and os.path.isdir(SHARED):
        pairs = extra_tables.run_pairs(render, metrics, SHARED, OUT, 320, 240)
        with atomic_open(os.path.join(OUT, "pairs.json")) as out:
            json.dump(pairs, out, indent=1)
    hybrid_ratio = None
    if not (args.quick or args.out_dir or args.default_only) and os.path.isdir(SHARED):
        hybrid_ratio = measure_hybrid_ratio(width, height)
    lmax = None
    if not (args.quick or args.out_dir or args.default_only) and os.path.isdir(SHARED) and "full" in args.env_modes:
        lmax = measure_lmax_choice(width, height)
    flops = None if args.quick or args.out_dir or args.default_only else measure_throughput(width, height)
    second = None if args.quick or args.out_dir or args.default_only else measure_second_resolution(args.env_modes.split(","))
    temporal = None if args.quick or args.out_dir else temporal_stability(16, 0.5, 320, 240)
    if temporal:
        with atomic_open(os.path.join(OUT, "temporal.json")) as out:
            json.dump(temporal, out, indent=1)
    if args.quick or args.out_dir:
        print(open(os.path.join(OUT, "results.csv")).read())
        return smoke_checks(results) if args.quick else 0
    write_report(results, results[0]["device"], width, height, str(datetime.date.today()), temporal, precompute, pairs,
                 hybrid_ratio, flops, second, lmax)
    return 0


def rerun_part(measure, needs_shared):
    """One part of the benchmark again, at the last full run's resolution, then its report."""
    last = os.path.join(OUT, "results.json")
    if not os.path.exists(last) or (needs_shared and not os.path.isdir(SHARED)):
        print(f"needs {last} (run the full benchmark first)" + (f" and {SHARED}" if needs_shared else ""))
        return 1
    measure(json.load(open(last)))
    return report_from_last_run()


def measure_hybrid_ratio(width, height):
    ratio = extra_tables.run_hybrid_ratio(render, list(scenes(False)), width, height)
    with atomic_open(os.path.join(OUT, "hybrid_ratio.json")) as out:
        json.dump(ratio, out, indent=1)
    return ratio


def measure_lmax_choice(width, height):
    envmaps = [("default sky", None)] + list(extra_tables.envmap_files(SHARED))
    shares = lmax_choice.residual_shares(ISD, envmaps)
    def flip_of(reference_png, png, mask_png):
        return flip(reference_png, png, mpimg.imread(mask_png)[..., 0] > 0.5)[:2]
    benchmark_scenes = [(index, name, scene_args) for index, (name, scene_args, _) in enumerate(scenes(False))]
    sweep = lmax_choice.hybrid_sweep(render, metrics, flip_of, benchmark_scenes, OUT, width, height)
    result = dict(shares=shares, sweep=sweep)
    with atomic_open(os.path.join(OUT, "lmax_choice.json")) as out:
        json.dump(result, out, indent=1)
    return result


def measure_second_resolution(env_modes):
    width, height = second_resolution.RESOLUTION
    second = second_resolution.run(run_scene, render, METHODS, list(scenes(False)), env_modes, width, height)
    with atomic_open(os.path.join(OUT, "second_resolution.json")) as out:
        json.dump(second, out, indent=1)
    return second


def measure_throughput(width, height):
    result = throughput.run_throughput(ISD, render, width, height)
    with atomic_open(os.path.join(OUT, "throughput.json")) as out:
        json.dump(result, out, indent=1)
    return result


def report_from_last_run():
    """docs/results.md and the plot again from out/bench/*.json, as the last full run wrote them."""
    def load(name):
        path = os.path.join(OUT, name)
        return json.load(open(path)) if os.path.exists(path) else None
    run = load("results.json")
    if not run:
        print(f"no {os.path.join(OUT, 'results.json')}: run the full benchmark first")
        return 1
    plot(run["results"], False)
    # The run's own date, not today's: a rewritten report still describes that run. Runs from
    # before the date was stored fall back to when results.json was written.
    run_date = run.get("date") or str(datetime.date.fromtimestamp(os.path.getmtime(os.path.join(OUT, "results.json"))))
    write_report(run["results"], run["results"][0]["device"], run["width"], run["height"], run_date,
                 load("temporal.json"), load("precompute.json"), load("pairs.json"), load("hybrid_ratio.json"),
                 load("throughput.json"), load("second_resolution.json"), load("lmax_choice.json"))
    return 0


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
    atomic_savefig(fig, os.path.join(DOCS, "images", prefix + "crops.png"), dpi=80)
    plt.close(fig)
    atomic_imsave(os.path.join(DOCS, "images", prefix + "reference.png"), images[labels[-1]])


def precomputation_cold_warm(width, height):
    """The one-off work of adaptive ISD on the default scene with an empty cache, then again warm."""
    import tempfile
    runs = {}
    with tempfile.TemporaryDirectory() as cache:
        for label in ("cold", "warm"):
            print(f"precomputation, {label} cache", flush=True)
            text = subprocess.run([ISD, "render", "--method", "isd", "--width", str(width), "--height", str(height),
                                   "--out", os.path.join(OUT, "precompute.exr")], check=True, capture_output=True,
                                  text=True, env=dict(os.environ, ISD_CACHE_DIR=cache)).stdout
            runs[label] = dict(precompute_ms=float(re.search(r"precomputation: ([0-9.]+) ms", text).group(1)),
                               gpu_setup_ms=float(re.search(r"GPU setup ([0-9.]+) ms", text).group(1)),
                               log=[line for line in text.splitlines() if line.startswith(("E_L", "ISD", "adaptive ISD ("))])
    return runs


def write_report(results, device, width, height, run_date, temporal=None, precompute=None, pairs=None,
                 hybrid_ratio=None, flops=None, second=None, lmax=None):
    lines = ["# Results: run time against error", "",
             f"Generated by `bench/benchmark.py` on {run_date} at {width}x{height}"
             + (f" (and at {second['width']}x{second['height']}, its own section, {second['date']})" if second else "")
             + ", device "
             f"**{device}** (a CPU Vulkan driver on a shared 2-core machine: absolute times are CPU times; "
             "same-run ratios are the figures to read). With `--env-mode sh` every method sees the same "
             "Hann-windowed E_15, so the comparison isolates filtering (the paper's setting); with "
             "`--env-mode full` the full envmap is sampled and the reference is SSAA 16x16 of it; there "
             "`isd15` is the full-frequency hybrid (ISD of E_L plus the footprint-filtered residual) and "
             "`isd15-sh` SH-only ISD judged against the full-frequency reference. `isd15` is adaptive ISD "
             "(the default), `isd15-plain` plain ISD on every mirror pixel, `isd15-bands` adaptive with the "
             "delta and dropped-band paths only, `isd15-2x` adaptive ISD with the footprint from a 2x G-buffer "
             "(`--footprint 2x`). Errors are against SSAA 16x16 (box filter); *mirror* "
             "columns are interior mirror pixels (pixel and its 8 neighbours one smooth, visible sheet of one "
             "mirror surface: same surface id, no crease, no self-occlusion; src/render/interior_mask.h). "
             "FLIP is NVIDIA's LDR-FLIP (flip-evaluator 1.7, 67 ppd) on the tonemapped PNGs; RMSE is "
             "linear HDR; PSNR is after the fixed tonemap. Times are medians of several frames (1 frame "
             "for SSAA 8x8 and above) and include every pass of the method (G-buffer included); compute passes are "
             "fence-timed (lavapipe's compute timestamps read near zero), and the *G-buffer* column is the graphics "
             "work alone by Vulkan timestamps (all N x N G-buffer passes of an SSAA frame).", "",
             "![time against error](images/time_vs_error.png)", ""]
    for result in results:
        ref = result["reference_ms"]
        lines += [f"## {result['name']}, `--env-mode {result['env_mode']}`", "",
                  f"SSAA 16x16 reference: {ref:.0f} ms. Interior mirror pixels: {result['mask_pixels']}.", ""]
        for label, text in sorted(result["paths"].items()):
            lines += [f"- {label}: {text}"]
        lines += ["",
                  "| method | frame ms | G-buffer ms (timestamps) | / SSAA16 time | RMSE all | RMSE mirror | PSNR all dB | "
                  "PSNR mirror dB | FLIP all | FLIP mirror |",
                  "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for row in result["rows"]:
            lines.append(f"| {row['method']} | {row['ms']:.1f} | {row.get('gbuffer_timestamp_ms', float('nan')):.1f} | "
                         f"{row['ms'] / ref:.3f} | {row['rmse_linear']:.5f} | "
                         f"{row['rmse_linear_mask']:.5f} | {row['psnr_tonemapped']:.2f} | {row['psnr_tonemapped_mask']:.2f} | "
                         f"{row['flip']:.4f} | {row['flip_mask']:.4f} |")
        lines += ["", f"Pareto front (time against interior-mirror error): RMSE: {', '.join(result['pareto_rmse'])}; "
                  f"FLIP: {', '.join(result['pareto_flip'])}.", "",
                  f"![crops]({'images/' + result['prefix'] + 'crops.png'})", ""]
        if result.get("degrees"):
            lines += extra_tables.degree_lines(result["name"], result["degrees"])
        if result["paths"]:
            lines += ["Where ISD's error is largest (LDR-FLIP of ISD against the reference, black 0 to yellow 1):", "",
                      f"![isd error]({'images/' + result['prefix'] + 'isd_flip_error.png'})", ""]
    if second:
        plot(second["results"], False, f"time_vs_error_{second['width']}x{second['height']}")
        lines += second_resolution.lines(second, CONVERGENCE[0], REFERENCE[0])
    if hybrid_ratio:
        lines += extra_tables.hybrid_ratio_lines(hybrid_ratio)
    if lmax:
        lines += lmax_choice.lines(lmax["shares"], lmax["sweep"])
    if flops:
        lines += throughput.throughput_lines(flops)
    if temporal:
        lines += ["## Temporal stability", "",
                  "Default scene, 16 frames of a camera orbit 0.5 degrees apart, 320x240. Mean frame-to-frame change "
                  "of interior mirror pixels (tonemapped display values, pixels interior in both frames) and its ratio to "
                  "the SSAA 16x16 reference's; the *temporal error* is the mean of |(I_k - I_k-1) - (R_k - R_k-1)|, how "
                  "far a method's frame-to-frame change is from the converged reference's: that is the flicker "
                  "aliasing adds (0 for the reference itself).", "",
                  "| method | mean change | / reference | temporal error |", "|---|---:|---:|---:|"]
        for label, value in temporal.items():
            lines.append(f"| {label} | {value['mean_change']:.5f} | {value['ratio']:.2f} | {value['temporal_error']:.5f} |")
        lines.append("")
    if pairs:
        lines += extra_tables.pair_lines(pairs, 320, 240)
    if precompute:
        cold, warm = precompute["cold"], precompute["warm"]
        lines += ["## One-off precomputation and its caches", "",
                  f"Adaptive ISD (L = 15) on the default scene, first with an empty cache, then again: precomputation "
                  f"{cold['precompute_ms']:.0f} ms cold, {warm['precompute_ms']:.0f} ms warm "
                  f"({100 * warm['precompute_ms'] / cold['precompute_ms']:.1f}%). Pipeline creation (GPU setup: LLVM "
                  f"compiles every pipeline on lavapipe, which keeps no pipeline cache of its own across runs) is apart: "
                  f"{cold['gpu_setup_ms']:.0f} ms cold, {warm['gpu_setup_ms']:.0f} ms warm. Warm log:", "", "```"]
        lines += warm["log"] + ["```", ""]
    lines += open(os.path.join(DOCS, "results_notes.md")).read().splitlines()
    with atomic_open(os.path.join(DOCS, "results.md")) as out:
        out.write("\n".join(lines) + "\n")
    print("wrote docs/results.md and its plot")


if __name__ == "__main__":
    sys.exit(main())
