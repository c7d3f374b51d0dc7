// The CPU's fused multiply-add throughput, measured rather than quoted: issue 5 states the ISD
// pass's rate as a share of "this machine's FMA peak", and on a shared machine that peak is only
// comparable with a pass timed in the same run.
//
// Each thread steps independent chains of x <- a x + b (one FMA, 2 flops per lane), enough chains
// to cover the FMA latency on two pipes, on the widest vectors the CPU runs natively.
#pragma once

#include <string>
#include <vector>

namespace isd {

// How wide the measured vectors are.
enum class FmaWidth { k128, k256, k512 };

struct FmaKernel {
  FmaWidth width;
  int lanes;          // floats per vector
  std::string name;   // e.g. "256-bit AVX2 FMA"
};

// The kernels this CPU can run, narrowest first (the 128-bit baseline always).
std::vector<FmaKernel> availableFmaKernels();

// kFmaChains chains of `lanes` floats, lane i of `count` starting at fmaStart(i, count), each
// stepped `steps` times by x <- kFmaA x + kFmaB; returns the sum over chains and lanes, so a test
// can check that every counted FMA ran.
constexpr int kFmaChains = 12;
constexpr float kFmaA = 1.0f - 1.0f / 1024.0f;
constexpr float kFmaB = 2.0f / 1024.0f;  // fixed point b / (1 - a) = 2
constexpr float fmaStart(int lane, int count) { return static_cast<float>(lane) / static_cast<float>(count); }
float runFmaChains(FmaWidth width, long steps);

// The closed form of `count` such lanes after `steps`, summed, in double:
// x_n = f + a^n (x_0 - f), f = b / (1 - a), x_0 = fmaStart(i, count). The CPU kernels and the
// compute shader (shaders/fma_peak.comp) are both checked against it.
double fmaChainsClosedFormSum(double a, double b, int count, long steps);

// Flops one runFmaChains call does.
inline double fmaChainFlops(const FmaKernel& kernel, long steps) {
  return 2.0 * kFmaChains * kernel.lanes * static_cast<double>(steps);
}

struct FmaPeak {
  double gflops = 0;   // median over the trials, all threads together
  int threads = 0;
  double trial_seconds = 0;
  int trials = 0;
};

// `threads` threads (0: one per hardware thread) each run the kernel for about `trial_seconds`;
// the median of `trials` such rounds.
FmaPeak measureFmaPeak(const FmaKernel& kernel, int threads, double trial_seconds, int trials);

}  // namespace isd
