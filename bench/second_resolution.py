"""The benchmark at its second resolution (issue 5: "at 640x480 and 1280x720"), in the same run.

The main tables are at the first resolution with every method; here the four benchmark scenes are
rendered again at 1280x720 with the methods the targets name (the SSAA ladder, the plain lookup,
FXAA, the cube map, adaptive ISD with the 1x and 2x footprints, and in `--env-mode full` SH-only ISD
beside the hybrid), each against its own SSAA 16x16 reference at that size. SSAA 32x32 is rendered
on the default scene in both modes to show the reference has converged there too, and the
hybrid's time against SH-only ISD is measured again in interleaved rounds. The per-scene
work is bench/benchmark.py's `run_scene`, so the errors, masks and timings mean the same as above.
"""
import datetime

import extra_tables  # bench/extra_tables.py

RESOLUTION = (1280, 720)
METHOD_LABELS = ["none", "fxaa12", "cubemap", "ssaa2", "ssaa4", "ssaa8", "isd15+fxaa12", "isd15-sh", "isd15", "isd15-2x"]
TAG = "hd_"  # image prefix under out/bench, apart from the first resolution's


def run(run_scene, render, methods, scenes, env_modes, width, height):
    """Every scene in every env mode at width x height, then the hybrid's time against SH-only ISD in
    interleaved rounds (issue 7's 1.5x) at that size; `run_scene` and `render` are bench/benchmark.py's."""
    chosen = [m for m in methods if m[0] in METHOD_LABELS]
    results = []
    for env_mode in env_modes:
        for index, (name, scene_args, is_default) in enumerate(scenes):
            print(f"{width}x{height}:", end=" ", flush=True)
            results.append(run_scene(index, name, scene_args, is_default, env_mode, width, height, chosen,
                                     convergence=is_default, tag=TAG, images=False))
    ratio = extra_tables.run_hybrid_ratio(render, scenes, width, height, tag=TAG) if "full" in env_modes else None
    return dict(date=str(datetime.date.today()), width=width, height=height, results=results, hybrid_ratio=ratio)


def lines(second, convergence_label, reference_label):
    """The report's section: one table per env mode (scene x method), the Pareto fronts, the plot."""
    width, height = second["width"], second["height"]
    out = [f"## The same at {width}x{height}", "",
           f"Measured {second['date']} in the same run: the four scenes again at {width}x{height}, each method against "
           f"SSAA 16x16 at that size (interior mirror pixels and all pixels; FLIP and RMSE as above). *SSAA16 ms / this* "
           "is the reference's time over the row's (how many times faster it is); the `ssaa32` row is SSAA 32x32 judged against "
           "SSAA 16x16, the reference's own error.", "",
           f"![time against error at {width}x{height}](images/time_vs_error_{width}x{height}.png)", ""]
    for env_mode in dict.fromkeys(r["env_mode"] for r in second["results"]):
        out += [f"**`--env-mode {env_mode}`**", "",
                "| scene | method | frame ms | SSAA16 ms / this | RMSE mirror | FLIP mirror | RMSE all | FLIP all |",
                "|---|---|---:|---:|---:|---:|---:|---:|"]
        fronts = []
        for result in (r for r in second["results"] if r["env_mode"] == env_mode):
            ref = result["reference_ms"]
            out.append(f"| {result['name']} | {reference_label} | {ref:.0f} | 1x | reference | | | |")
            for row in result["rows"]:
                out.append(f"| {result['name']} | {row['method']} | {row['ms']:.1f} | {ref / row['ms']:.1f}x | "
                           f"{row['rmse_linear_mask']:.5f} | {row['flip_mask']:.4f} | {row['rmse_linear']:.5f} | "
                           f"{row['flip']:.4f} |")
            fronts.append(f"- {result['name']}: RMSE {', '.join(result['pareto_rmse'])}; "
                          f"FLIP {', '.join(result['pareto_flip'])}.")
        out += ["", f"Pareto fronts (time against interior-mirror error; {convergence_label} left out):", ""] + fronts + [""]
    if second.get("hybrid_ratio"):
        out += extra_tables.hybrid_ratio_lines(second["hybrid_ratio"], f"**The hybrid's time against SH-only ISD at "
                                               f"{width}x{height} (interleaved rounds)**")
    return out
