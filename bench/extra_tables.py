"""Two side tables of the benchmark (bench/benchmark.py calls them with its own render/metrics):

- other degrees: ISD at L = 7 and 30 against SSAA 4x4 and the plain lookup, each against the
  SSAA 16x16 reference of *its own* E_L (a different L is a different band-limited envmap, so
  errors are only comparable within one L);
- every pair: each shared scene with each shared envmap at a small size, the few methods the
  targets name (none, SSAA 4x4, adaptive and plain ISD at L = 15), so no pair is left unmeasured;
  and the same pairs with `--env-mode full` (none, SSAA 4x4, the hybrid with the 1x and the 2x
  footprint, against SSAA 16x16 of the full envmap);
- the hybrid's time against SH-only ISD's, from interleaved rounds (issue 7's 1.5x target).
"""
import datetime
import os
import re
import statistics

DEGREE_METHODS = [("none", ["--method", "none"], 3), ("ssaa4", ["--method", "ssaa", "--ssaa", "4"], 1),
                  ("isd", ["--method", "isd"], 3), ("isd-plain", ["--method", "isd", "--adaptive", "off"], 3)]
PAIR_METHODS = DEGREE_METHODS
FULL_PAIR_METHODS = [("none", ["--method", "none"], 1), ("ssaa4", ["--method", "ssaa", "--ssaa", "4"], 1),
                     ("isd", ["--method", "isd"], 3), ("isd-2x", ["--method", "isd", "--footprint", "2x"], 3)]


def scene_files(shared):
    """(name, path) of every glTF/GLB scene under shared/scenes, one per folder."""
    root = os.path.join(shared, "scenes")
    for folder in sorted(os.listdir(root)):
        files = [f for f in sorted(os.listdir(os.path.join(root, folder))) if f.endswith((".gltf", ".glb"))]
        if files:
            yield folder, os.path.join(root, folder, files[0])


def envmap_files(shared):
    root = os.path.join(shared, "envmaps")
    for name in sorted(os.listdir(root)):
        if name.endswith((".hdr", ".exr")):
            yield os.path.splitext(name)[0], os.path.join(root, name)


def _table(render, metrics, tag, scene_args, methods, width, height, mask_exr):
    ref_exr, _, ref_ms, _ = render(tag + "ssaa16", scene_args, ["--method", "ssaa", "--ssaa", "16"], 1, width, height)
    rows = [dict(method="ssaa16", ms=ref_ms)]
    for label, args, frames in methods:
        exr, _, ms, _ = render(tag + label, scene_args, args, frames, width, height)
        m = metrics(ref_exr, exr, mask_exr)
        rows.append(dict(method=label, ms=ms, rmse=m["rmse_linear"], rmse_mask=m["rmse_linear_mask"],
                         psnr_mask=m["psnr_tonemapped_mask"]))
    return rows


def run_degrees(render, metrics, prefix, scene_args, width, height, mask_exr, degrees=(7, 30)):
    results = {}
    for lmax in degrees:
        print(f"  other degree: L = {lmax}", flush=True)
        results[lmax] = _table(render, metrics, f"{prefix}L{lmax}_", scene_args + ["--lmax", str(lmax)],
                               DEGREE_METHODS, width, height, mask_exr)
    return results


def run_pairs(render, metrics, shared, out, width, height):
    rows = []
    scenes, envmaps = list(scene_files(shared)), list(envmap_files(shared))
    for s, (scene_name, scene_path) in enumerate(scenes):
        aov = os.path.join(out, f"pair{s}_aov")
        render(f"pair{s}_mask", ["--scene", scene_path], ["--method", "isd"], 1, width, height, ["--aov", aov])
        for e, (env_name, env_path) in enumerate(envmaps):
            print(f"pair {s * len(envmaps) + e + 1}/{len(scenes) * len(envmaps)}: {scene_name} + {env_name}", flush=True)
            scene_args = ["--scene", scene_path, "--env", env_path]
            mask = os.path.join(aov, "interior_mirror.exr")
            table = _table(render, metrics, f"pair{s}_{e}_", scene_args, PAIR_METHODS, width, height, mask)
            full = _table(render, metrics, f"pair{s}_{e}_full_", scene_args + ["--env-mode", "full"], FULL_PAIR_METHODS,
                          width, height, mask)
            rows.append(dict(scene=scene_name, envmap=env_name, rows=table, full_rows=full))
    return rows


def degree_lines(name, degrees):
    lines = [f"**{name}**, other degrees (errors against SSAA 16x16 of the same E_L; interior mirror RMSE):", "",
             "| L | SSAA16 ms | none ms / RMSE | SSAA 4x4 ms / RMSE | ISD adaptive ms / RMSE | ISD plain ms / RMSE |",
             "|---:|---:|---:|---:|---:|---:|"]
    for lmax, rows in degrees.items():
        by = {r["method"]: r for r in rows}
        cells = [f"{by[m]['ms']:.0f} / {by[m]['rmse_mask']:.4f}" for m in ("none", "ssaa4", "isd", "isd-plain")]
        lines.append(f"| {lmax} | {by['ssaa16']['ms']:.0f} | " + " | ".join(cells) + " |")
    return lines + [""]


def _pair_table(pairs, key, methods, cell, extra_cells):
    """One row per pair: scene, envmap, `cell(row)` of each method, then `extra_cells(by_method)`."""
    lines = []
    for pair in pairs:
        by = {r["method"]: r for r in pair[key]}
        cells = [cell(by[m]) for m in methods] + extra_cells(by)
        lines.append(f"| {pair['scene']} | {pair['envmap']} | " + " | ".join(cells) + " |")
    return lines + [""]


def pair_lines(pairs, width, height):
    lines = [f"## Every shared scene with every shared envmap ({width}x{height}, `--env-mode sh`, L = 15)", "",
             "Interior mirror RMSE against SSAA 16x16, frame ms in brackets. *ISD < SSAA4* says whether adaptive ISD's "
             "error is below SSAA 4x4's; *speed-up* is SSAA 16x16's time over adaptive ISD's.", "",
             "| scene | envmap | none | SSAA 4x4 | ISD adaptive | ISD plain | ISD < SSAA4 | speed-up vs SSAA16 |",
             "|---|---|---:|---:|---:|---:|:---:|---:|"]
    lines += _pair_table(pairs, "rows", ("none", "ssaa4", "isd", "isd-plain"),
                         lambda r: f"{r['rmse_mask']:.4f} ({r['ms']:.0f})",
                         lambda by: ["yes" if by["isd"]["rmse_mask"] < by["ssaa4"]["rmse_mask"] else "no",
                                     f"{by['ssaa16']['ms'] / by['isd']['ms']:.1f}x"])
    if not all("full_rows" in pair for pair in pairs):
        return lines
    lines += [f"## Every shared scene with every shared envmap, `--env-mode full` ({width}x{height}, L = 15)", "",
              "RMSE against SSAA 16x16 of the full envmap, interior mirror pixels / all pixels, frame ms in brackets. "
              "*hybrid* is adaptive ISD of E_L plus the filtered residual (`--method isd --env-mode full`), *2x* the "
              "same with `--footprint 2x`; the last column says which hybrids are below SSAA 4x4 on both errors.", "",
              "| scene | envmap | none | SSAA 4x4 | hybrid | hybrid 2x | below SSAA4 |",
              "|---|---|---:|---:|---:|---:|:---:|"]

    def below(by):
        names = [name for name, m in (("1x", "isd"), ("2x", "isd-2x"))
                 if by[m]["rmse_mask"] < by["ssaa4"]["rmse_mask"] and by[m]["rmse"] < by["ssaa4"]["rmse"]]
        return [", ".join(names) or "neither"]
    return lines + _pair_table(pairs, "full_rows", ("none", "ssaa4", "isd", "isd-2x"),
                               lambda r: f"{r['rmse_mask']:.3f} / {r['rmse']:.3f} ({r['ms']:.0f})", below)


RATIO_METHODS = [("sh", ["--method", "isd", "--env-mode", "sh"]), ("hybrid", ["--method", "isd", "--env-mode", "full"]),
                 ("hybrid-2x", ["--method", "isd", "--env-mode", "full", "--footprint", "2x"])]


def run_hybrid_ratio(render, scenes, width, height, rounds=5, frames=5, tag=""):
    """SH-only ISD, the hybrid and the 2x hybrid, one after the other, `rounds` times per scene.

    The machine's speed drifts by up to 2x within minutes, so a ratio of two rows rendered minutes
    apart (the scene tables) is noisy; a ratio of medians over interleaved rounds much less so.
    """
    rows = []
    for index, (name, scene_args, _) in enumerate(scenes):
        ms = {label: [] for label, _ in RATIO_METHODS}
        residual_ms = []  # the 1x hybrid's residual pass (fence-timed), median over its frames
        small_ms = []  # SH-only ISD's delta and cubature passes, which the hybrid leaves to its residual pass
        for r in range(rounds):
            print(f"hybrid against SH-only: {name}, round {r + 1}/{rounds}", flush=True)
            for label, args in RATIO_METHODS:
                _, _, frame_ms, text = render(f"{tag}ratio{index}_{label}", scene_args, args, frames, width, height)
                ms[label].append(frame_ms)
                if label == "hybrid":
                    residual_ms.append(float(re.search(r"incl\. residual ([0-9.]+)", text).group(1)))
                if label == "sh":
                    small_ms.append(sum(float(m.group(1)) for m in
                                        re.finditer(r"(?:delta|cubature) \d+ \(([0-9.]+) ms\)", text)))
        rows.append(dict(scene=name, ms=ms, residual_ms=residual_ms, sh_small_paths_ms=small_ms))
    return dict(date=str(datetime.date.today()), width=width, height=height, rounds=rounds, frames=frames, rows=rows)


def hybrid_ratio_lines(ratio, heading="## The hybrid's time against SH-only ISD (interleaved rounds)"):
    within = all("residual_ms" in row for row in ratio["rows"])  # runs before session 19 did not keep it
    small = all("sh_small_paths_ms" in row for row in ratio["rows"])
    lines = [heading, "",
             f"Measured {ratio['date']} at {ratio['width']}x{ratio['height']}: per scene, {ratio['rounds']} rounds of "
             "SH-only ISD (`--method isd --env-mode sh`), the hybrid (`--env-mode full`) and the 2x hybrid "
             f"(`--footprint 2x`), one after the other, {ratio['frames']} frames each; the columns are medians over "
             "the rounds of each render's median frame, and the range is that of the rounds' own ratios. Issue 7 "
             "asks for the hybrid within 1.5x of SH-only ISD."
             + (" The last two columns take both sides from the same renders: the hybrid's frame over that frame "
                "less its residual pass (fence-timed), which is the SH-only work of the frame, so the machine's "
                "drift between two renders drops out" + (
                    ", plus the delta and cubature passes of the round's SH-only render (a few ms), which the hybrid "
                    "leaves to its residual pass." if small else ".") if within else ""), "",
             "| scene | SH-only ISD ms | hybrid ms | hybrid / SH-only | rounds' range | hybrid 2x ms | 2x / SH-only |"
             + (" within the hybrid's frames | its rounds' range |" if within else ""),
             "|---|---:|---:|---:|---:|---:|---:|" + ("---:|---:|" if within else "")]
    for row in ratio["rows"]:
        ms = row["ms"]
        sh, hybrid, two = (statistics.median(ms[k]) for k in ("sh", "hybrid", "hybrid-2x"))
        rounds = [h / s for h, s in zip(ms["hybrid"], ms["sh"])]
        line = (f"| {row['scene']} | {sh:.1f} | {hybrid:.1f} | {hybrid / sh:.2f} | "
                f"{min(rounds):.2f}-{max(rounds):.2f} | {two:.1f} | {two / sh:.2f} |")
        if within:
            extra = row["sh_small_paths_ms"] if small else [0.0] * len(ms["hybrid"])
            own = [h / (h - r + e) for h, r, e in zip(ms["hybrid"], row["residual_ms"], extra)]
            line += f" {statistics.median(own):.2f} | {min(own):.2f}-{max(own):.2f} |"
        lines.append(line)
    return lines + [""]
