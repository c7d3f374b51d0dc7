#include "core/fma_peak.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace isd {
namespace {

typedef float Float4 __attribute__((vector_size(16)));
typedef float Float8 __attribute__((vector_size(32)));
typedef float Float16 __attribute__((vector_size(64)));

// Inlined into each width's entry point, which carries that width's target: the vector type is
// lowered with the caller's instruction set. `volatile` on the step count keeps the compiler
// from folding the loop into a closed form.
template <typename V>
[[gnu::always_inline]] inline float fmaChains(long steps) {
  constexpr int kLanes = sizeof(V) / sizeof(float);
  // Every lane of every chain starts apart (fmaStart), or the compiler merges identical chains.
  V x[kFmaChains];
  for (int c = 0; c < kFmaChains; ++c)
    for (int lane = 0; lane < kLanes; ++lane) x[c][lane] = fmaStart(c * kLanes + lane, kFmaChains * kLanes);
  const V a = V{} + kFmaA, b = V{} + kFmaB;
  const volatile long count = steps;
  for (long n = 0; n < count; ++n)
    for (int c = 0; c < kFmaChains; ++c) x[c] = x[c] * a + b;  // contracted to one FMA (-ffp-contract=fast)
  float sum = 0.0f;
  for (int c = 0; c < kFmaChains; ++c)
    for (int lane = 0; lane < kLanes; ++lane) sum += x[c][lane];
  return sum;
}

// The baseline every CPU of the target runs (on x86-64 SSE2: a multiply and an add, still two flops).
float fma128(long steps) { return fmaChains<Float4>(steps); }
#if defined(__x86_64__)
[[gnu::target("avx2,fma")]] float fma256(long steps) { return fmaChains<Float8>(steps); }
[[gnu::target("avx512f")]] float fma512(long steps) { return fmaChains<Float16>(steps); }
#endif

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::vector<FmaKernel> availableFmaKernels() {
  std::vector<FmaKernel> kernels;
#if defined(__x86_64__)
  kernels.push_back({FmaWidth::k128, 4, "128-bit SSE2 (multiply and add)"});
  if (__builtin_cpu_supports("fma") && __builtin_cpu_supports("avx2"))
    kernels.push_back({FmaWidth::k256, 8, "256-bit AVX2 FMA"});
  if (__builtin_cpu_supports("avx512f")) kernels.push_back({FmaWidth::k512, 16, "512-bit AVX-512 FMA"});
#else
  kernels.push_back({FmaWidth::k128, 4, "128-bit multiply-add"});
#endif
  return kernels;
}

double fmaChainsClosedFormSum(double a, double b, int count, long steps) {
  const double fixed_point = b / (1.0 - a), decay = std::pow(a, static_cast<double>(steps));
  double sum = 0.0;
  for (int i = 0; i < count; ++i) sum += fixed_point + decay * (fmaStart(i, count) - fixed_point);
  return sum;
}

float runFmaChains(FmaWidth width, long steps) {
#if defined(__x86_64__)
  if (width == FmaWidth::k512) return fma512(steps);
  if (width == FmaWidth::k256) return fma256(steps);
#endif
  (void)width;
  return fma128(steps);
}

FmaPeak measureFmaPeak(const FmaKernel& kernel, int threads, double trial_seconds, int trials) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Size one trial's steps from a short calibration run on one thread.
  long steps = 1 << 16;
  for (;;) {
    auto start = std::chrono::steady_clock::now();
    volatile float sink = runFmaChains(kernel.width, steps);
    (void)sink;
    const double seconds = secondsSince(start);
    if (seconds > 0.02 || steps > (1L << 40)) {
      steps = std::max(1L, static_cast<long>(steps * trial_seconds / std::max(seconds, 1e-9)));
      break;
    }
    steps *= 4;
  }
  std::vector<double> rates;
  for (int t = 0; t < trials; ++t) {
    std::vector<std::thread> workers;
    std::vector<float> sums(threads);
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < threads; ++i)
      workers.emplace_back([&, i] { sums[i] = runFmaChains(kernel.width, steps); });
    for (std::thread& worker : workers) worker.join();
    rates.push_back(threads * fmaChainFlops(kernel, steps) / secondsSince(start) * 1e-9);
  }
  std::sort(rates.begin(), rates.end());
  return FmaPeak{rates[rates.size() / 2], threads, trial_seconds, trials};
}

}  // namespace isd
