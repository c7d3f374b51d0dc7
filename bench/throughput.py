"""The ISD pass's throughput against this machine's FMA peak, measured side by side (issue 5).

Issue 5 models the pass's work at about 9.3 flops per SH basis function per direction (the paper's
order of the sums) and asks for at least 40 % of the machine's FMA peak for the pass's own
operation count. The generated shader sums in the swapped order (src/render/isd_shader_source.h),
about half the model's flops, so both are reported: the rate by the model (the paper's order's
work per second) and by the shader's own count (`isd render` prints both). A shared machine's speed drifts within minutes,
so each round measures the peak (`isd fma-peak`) and then renders plain ISD on the default scene
(`--adaptive off`: every table pixel runs every direction), and the share is taken per round.
"""
import datetime
import re
import statistics
import subprocess

# (label, render flags, frames per render)
THROUGHPUT_METHODS = [("pairs L=15", ["--method", "isd", "--lmax", "15", "--adaptive", "off"], 5),
                      ("general L=15", ["--method", "isd", "--lmax", "15", "--adaptive", "off",
                                        "--isd-directions", "general"], 5),
                      ("pairs L=30", ["--method", "isd", "--lmax", "30", "--adaptive", "off"], 3)]
WORK = re.compile(r"ISD work .*?: (\d+) pixels x (\d+) directions x (\d+) basis functions = ([\d.]+) GFLOP in "
                  r"([\d.]+) ms: ([\d.]+) GFLOP/s")
OWN_WORK = re.compile(r"ISD work \(the generated shader's own count, .*?\): ([\d.]+) GFLOP in [\d.]+ ms: ([\d.]+) GFLOP/s")


def fma_peak(isd):
    """The CPU's FMA peak, its rate per vector width, and a pure-FMA compute shader's rate on the device."""
    text = subprocess.run([isd, "fma-peak", "--trials", "3", "--vulkan"], check=True, capture_output=True,
                          text=True).stdout
    widths = {m.group(1): float(m.group(2)) for m in re.finditer(r"^(\d+-bit [^:]*): ([\d.]+) GFLOP/s", text, re.M)}
    shader = float(re.search(r"compute shader on .*?: ([\d.]+) GFLOP/s", text).group(1))
    return float(re.search(r"FMA peak: ([\d.]+) GFLOP/s", text).group(1)), widths, shader


def run_throughput(isd, render, width, height, rounds=5):
    measured = {label: [] for label, _, _ in THROUGHPUT_METHODS}
    peaks, widths, shaders = [], [], []
    for r in range(rounds):
        print(f"ISD throughput against the FMA peak: round {r + 1}/{rounds}", flush=True)
        peak, by_width, shader = fma_peak(isd)
        peaks.append(peak)
        widths.append(by_width)
        shaders.append(shader)
        for label, args, frames in THROUGHPUT_METHODS:
            text = render("throughput_" + label.replace(" ", "_").replace("=", ""), [], args, frames, width, height)[3]
            found = WORK.search(text)
            pixels, directions, basis, gflop, ms, rate = found.groups()
            own_gflop, own_rate = OWN_WORK.search(text).groups()
            measured[label].append(dict(pixels=int(pixels), directions=int(directions), basis=int(basis),
                                        gflop=float(gflop), ms=float(ms), gflops=float(rate), peak=peak,
                                        own_gflop=float(own_gflop), own_gflops=float(own_rate), shader_peak=shader))
    return dict(date=str(datetime.date.today()), width=width, height=height, rounds=rounds, peaks=peaks,
                widths=widths, shader_peaks=shaders, rows=measured)


def throughput_lines(result):
    peaks = result["peaks"]
    width_names = list(result["widths"][0])
    width_text = ", ".join(f"{name} {statistics.median(w[name] for w in result['widths']):.0f}" for name in width_names)
    lines = ["## The ISD pass's throughput against the FMA peak (interleaved rounds)", "",
             f"Measured {result['date']} on the default scene at {result['width']}x{result['height']}: "
             f"{result['rounds']} rounds, each `isd fma-peak --vulkan` (this CPU's fused multiply-adds on every "
             "hardware thread, median of 3 trials per vector width, then the FMA shader below) and then plain ISD (`--adaptive off`) at each setting "
             "below. Work over the pixels that run the table (the delta pixels are one evaluation each and are "
             "left out), counted two ways: by issue 5's model, 9.3 flops per SH basis function per direction (the "
             "paper's order of the sums), and by the generated shader's own operations (the sums swapped: "
             "docs/method.md \"ISD\"; a multiply, add or subtract one flop, an FMA two). The ISD pass is "
             "fence-timed; the share of the peak is taken per round, and the columns are medians over the rounds "
             f"(range in brackets). FMA peak, median over the rounds: {statistics.median(peaks):.0f} GFLOP/s "
             f"({width_text} GFLOP/s by vector width; llvmpipe here compiles for 256-bit vectors). Issue 5 asks "
             "for at least 40 % for the pass's own operation count. The last column divides the own count's rate by "
             "what a compute shader of nothing but independent FMA "
             "chains reaches on the same device in the same round (`isd fma-peak --vulkan`, shaders/fma_peak.comp): "
             f"{statistics.median(result['shader_peaks']):.0f} GFLOP/s, "
             f"{statistics.median(100 * s / p for s, p in zip(result['shader_peaks'], peaks)):.0f} % of the CPU's "
             "peak, the driver's own ceiling for arithmetic.", "",
             "| plain ISD | directions | ISD pass ms | model: GFLOP per frame | model: GFLOP/s | model: % of the FMA peak | "
             "own: GFLOP per frame | own: GFLOP/s | own: % of the FMA peak | own: % of the FMA shader |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]

    def share(values):
        return f"{statistics.median(values):.1f} ({min(values):.1f}-{max(values):.1f})"

    for label, runs in result["rows"].items():
        ms = [run["ms"] for run in runs]
        lines.append(f"| {label} | {runs[0]['directions']} | {statistics.median(ms):.1f} ({min(ms):.0f}-{max(ms):.0f}) | "
                     f"{runs[0]['gflop']:.2f} | {statistics.median(run['gflops'] for run in runs):.1f} | "
                     f"{share([100 * run['gflops'] / run['peak'] for run in runs])} | "
                     f"{runs[0]['own_gflop']:.2f} | {statistics.median(run['own_gflops'] for run in runs):.1f} | "
                     f"{share([100 * run['own_gflops'] / run['peak'] for run in runs])} | "
                     f"{statistics.median(100 * run['own_gflops'] / run['shader_peak'] for run in runs):.0f} |")
    return lines + [""]
