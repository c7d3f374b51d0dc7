"""Which L for the full-frequency hybrid (issue 7: "choose L per envmap so that the residual's share
of energy is small where footprints are wide (report it)").

Two tables for docs/results.md, from `benchmark.py --lmax-only`:
- per envmap, the share of its luminance energy that the residual E - E_L keeps through an isotropic
  Gaussian footprint of width sigma (`isd sh residual-share`), for several L and for the L that
  `--lmax auto` picks;
- per benchmark scene, the hybrid at several L (and `--lmax auto`) against the last full run's SSAA
  16x16 reference of the full envmap: errors from one render each, and the frame time against
  SH-only ISD at L = 15 (the paper's comparison) in interleaved rounds.
"""
import datetime
import json
import os
import re
import statistics
import subprocess
import tempfile

DEGREES = [5, 7, 10, 15, 20, 30]
WIDTHS = [0.05, 0.1, 0.2]
SWEEP = ["5", "10", "15", "20", "30", "auto"]


def residual_shares(isd, envmaps):
    """envmaps: (name, path or None for the built-in sky)."""
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        for name, path in envmaps:
            if path is None:
                subprocess.run([isd, "make-assets", "--out-dir", scratch], check=True, capture_output=True)
                path = os.path.join(scratch, "default_env.exr")
            print(f"residual share: {name}", flush=True)
            out = subprocess.run([isd, "sh", "residual-share", "--env", path, "--degrees",
                                  ",".join(map(str, DEGREES)), "--widths", ",".join(map(str, WIDTHS))],
                                 check=True, capture_output=True, text=True).stdout
            auto = subprocess.run([isd, "render", "--env", path, "--method", "none", "--lmax", "auto", "--width", "8",
                                   "--height", "8", "--out", os.path.join(scratch, "auto.exr")],
                                  check=True, capture_output=True, text=True).stdout
            auto_l = int(re.search(r"--lmax auto: L = (\d+)", auto).group(1))
            at_auto = subprocess.run([isd, "sh", "residual-share", "--env", path, "--degrees", str(auto_l), "--widths",
                                      ",".join(map(str, WIDTHS))], check=True, capture_output=True, text=True).stdout
            table = json.loads(out)
            rows.append(dict(envmap=name, auto_lmax=auto_l, spectrum_lmax=table["spectrum_lmax"],
                             shares=table["shares"], auto_shares=json.loads(at_auto)["shares"]))
    return rows


def isd_passes_ms(text):
    """The ISD-side passes of `isd render`'s frame (the ISD paths, and the hybrid's residual pass)."""
    return float(re.search(r"ISD ([0-9.]+)(?: incl\.|,)", text).group(1))


def within_frame(frame_ms, isd_ms, sh_isd_ms):
    """A frame over itself with its ISD-side passes swapped for SH-only ISD's (same round): both
    sides share the G-buffer, shading and curvature passes of one render, so the machine's drift
    between two renders only reaches the (fence-timed) ISD passes."""
    return frame_ms / (frame_ms - isd_ms + sh_isd_ms)


def hybrid_sweep(render, metrics, flip, scenes, out, width, height, rounds=5, frames=5):
    """scenes: (index, name, scene_args) of the last full run, whose full-mode SSAA 16x16 and
    interior mask are out/bench/full<index>_*."""
    rows = []
    for index, name, scene_args in scenes:
        ref_exr, ref_png = (os.path.join(out, f"full{index}_ssaa16.{ext}") for ext in ("exr", "png"))
        mask_exr = os.path.join(out, f"full{index}_aov", "interior_mirror.exr")
        mask_png = os.path.join(out, f"full{index}_aov", "interior_mirror.png")
        errors, lmax_used = {}, {}
        ms = {label: [] for label in ["sh15"] + SWEEP}
        isd_ms = {label: [] for label in ["sh15"] + SWEEP}  # every ISD-side pass, the residual's included
        for r in range(rounds):
            print(f"hybrid against L: {name}, round {r + 1}/{rounds}", flush=True)
            _, _, sh_ms, text = render(f"lmax{index}_sh15", scene_args, ["--method", "isd", "--env-mode", "sh"], frames,
                                       width, height)
            ms["sh15"].append(sh_ms)
            isd_ms["sh15"].append(isd_passes_ms(text))
            for lmax in SWEEP:
                exr, png, frame_ms, text = render(f"lmax{index}_full{lmax}", scene_args,
                                                  ["--method", "isd", "--env-mode", "full", "--lmax", lmax], frames,
                                                  width, height)
                ms[lmax].append(frame_ms)
                isd_ms[lmax].append(isd_passes_ms(text))
                if r == 0:
                    m = metrics(ref_exr, exr, mask_exr)
                    flip_all, flip_mask = flip(ref_png, png, mask_png)
                    errors[lmax] = dict(rmse=m["rmse_linear"], rmse_mask=m["rmse_linear_mask"], flip=flip_all,
                                        flip_mask=flip_mask)
                    found = re.search(r"--lmax auto: L = (\d+)", text)
                    lmax_used[lmax] = int(found.group(1)) if found else int(lmax)
        rows.append(dict(scene=name, errors=errors, ms=ms, isd_ms=isd_ms, lmax_used=lmax_used))
    return dict(date=str(datetime.date.today()), width=width, height=height, rounds=rounds, frames=frames, rows=rows)


def lines(shares, sweep):
    out = ["## Which L for the hybrid (issue 7)", ""]
    if shares:
        out += ["The residual's share of each envmap's energy once a footprint has filtered it (`isd sh "
                "residual-share`: the Rec. 709 luminance of the linear envmap projected to the band in the second "
                "column, 120 or the highest its size holds; a Gaussian footprint of width sigma taken isotropic; "
                "Hann window; src/sh/residual_share.h). The last column is at the L that `--lmax auto` picks for "
                "the envmap (its own rule: the tonemapped energy dropped).",
                "", "| envmap | spectrum to l | sigma (rad) | " + " | ".join(f"L = {d}" for d in DEGREES)
                + " | `--lmax auto` |", "|---|---:|---:|" + "---:|" * (len(DEGREES) + 1)]
        for row in shares:
            for sigma in WIDTHS:
                cells = [next(s["share"] for s in row["shares"] if s["sigma"] == sigma and s["lmax"] == d)
                         for d in DEGREES]
                auto = next(s["share"] for s in row["auto_shares"] if s["sigma"] == sigma)
                out.append(f"| {row['envmap']} | {row.get('spectrum_lmax', '')} | {sigma:g} | "
                           + " | ".join(f"{100 * c:.1f} %" for c in cells)
                           + f" | {100 * auto:.1f} % (L = {row['auto_lmax']}) |")
        out.append("")
    if sweep:
        out += [f"The hybrid (`--env-mode full`, adaptive) at each L against the last full run's SSAA 16x16 of the "
                f"full envmap, {sweep['width']}x{sweep['height']}, measured {sweep['date']}: errors from one render "
                f"(interior mirror pixels; all pixels in brackets), time as the median over {sweep['rounds']} "
                f"interleaved rounds ({sweep['frames']} frames each) of the round's ratio to SH-only ISD at L = 15 "
                "(`--env-mode sh`, the paper's comparison), with the rounds' range. *Within the frame* is the "
                "hybrid's frame over the same frame with its ISD-side passes (the ISD paths and the residual) "
                "swapped for those of the round's SH-only render: both sides then share one render's G-buffer, "
                "shading and curvature, and the drift between renders reaches only the fence-timed passes.", "",
                "| scene | L | RMSE | mean FLIP | frame ms | / SH-only ISD (L = 15) | rounds' range | "
                "within the frame | its range |", "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
        for row in sweep["rows"]:
            sh = row["ms"]["sh15"]
            for lmax in SWEEP:
                e, ms = row["errors"][lmax], row["ms"][lmax]
                ratios = [h / s for h, s in zip(ms, sh)]
                own = [within_frame(h, i, si) for h, i, si in zip(ms, row["isd_ms"][lmax], row["isd_ms"]["sh15"])]
                label = lmax if lmax != "auto" else f"auto ({row['lmax_used'][lmax]})"
                out.append(f"| {row['scene']} | {label} | {e['rmse_mask']:.4f} ({e['rmse']:.4f}) | "
                           f"{e['flip_mask']:.4f} ({e['flip']:.4f}) | {statistics.median(ms):.1f} | "
                           f"{statistics.median(ratios):.2f} | {min(ratios):.2f}-{max(ratios):.2f} | "
                           f"{statistics.median(own):.2f} | {min(own):.2f}-{max(own):.2f} |")
        out.append("")
    return out
