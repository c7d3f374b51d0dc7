// `isd fma-peak`: this CPU's measured fused multiply-add throughput, per vector width and overall,
// the yardstick for the ISD pass's GFLOP/s (issue 5: a share of the machine's FMA peak). The
// benchmark runs it beside the ISD pass it compares with, since a shared machine drifts.
#include <cstdio>

#include "app/args.h"
#include "app/commands.h"
#include "core/error.h"
#include "core/fma_peak.h"

namespace isd::app {

int runFmaPeak(const Words& words) {
  Args args(words, {"seconds", "trials", "threads", "device"}, {"help", "vulkan"});
  if (args.has("help")) {
    std::puts("usage: isd fma-peak [--seconds S] [--trials N] [--threads T] [--vulkan [--device NAME]]\n"
              "  --seconds S   length of one trial (default 0.3, at most 10)\n"
              "  --trials N    trials per vector width; the median is reported (default 5, at most 101)\n"
              "  --threads T   threads (default: one per hardware thread, at most 1024)\n"
              "  --vulkan      also a compute shader of FMAs on the Vulkan device (NAME: a substring of its name)");
    return 0;
  }
  const double seconds = args.getDouble("seconds", 0.3);
  if (!(seconds > 0.0 && seconds <= 10.0)) throw Error(ExitCode::kUsage, "--seconds must be in (0, 10]");
  const int trials = args.getInt("trials", 5);
  if (trials < 1 || trials > 101) throw Error(ExitCode::kUsage, "--trials must be in 1..101");
  const int threads = args.getInt("threads", 0);
  if (threads < 0 || threads > 1024) throw Error(ExitCode::kUsage, "--threads must be in 0..1024 (0: all)");
  if (args.has("device") && !args.has("vulkan")) throw Error(ExitCode::kUsage, "--device goes with --vulkan");

  const std::vector<FmaKernel> kernels = availableFmaKernels();
  const FmaKernel* best = nullptr;
  double best_gflops = 0.0;
  for (const FmaKernel& kernel : kernels) {
    FmaPeak peak = measureFmaPeak(kernel, threads, seconds, trials);
    std::printf("%s: %.1f GFLOP/s (%d threads, median of %d trials of %.2f s)\n", kernel.name.c_str(), peak.gflops,
                peak.threads, peak.trials, peak.trial_seconds);
    std::fflush(stdout);
    if (peak.gflops > best_gflops) best_gflops = peak.gflops, best = &kernel;
  }
  if (best == nullptr) throw Error(ExitCode::kInternal, "no FMA kernel measured a positive rate");
  std::printf("FMA peak: %.1f GFLOP/s (%s)\n", best_gflops, best->name.c_str());
  if (args.has("vulkan")) printShaderFmaPeak(args.getString("device", ""), trials);
  return 0;
}

}  // namespace isd::app
