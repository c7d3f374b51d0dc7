// The FMA yardstick counts only work it does: each kernel's result equals the closed form of its
// chains after exactly the counted steps, so a kernel that skipped or merged steps fails.
#include <gtest/gtest.h>

#include <cmath>

#include "core/fma_peak.h"

namespace isd {
namespace {

// x_n = f + a^n (x_0 - f), f = b / (1 - a), summed over every lane of every chain, in double.
double closedFormSum(int lanes, long steps) {
  const double a = kFmaA, fixed_point = kFmaB / (1.0 - a), decay = std::pow(a, static_cast<double>(steps));
  const int count = kFmaChains * lanes;
  double sum = 0.0;
  for (int i = 0; i < count; ++i) sum += fixed_point + decay * (fmaStart(i, count) - fixed_point);
  return sum;
}

TEST(FmaPeak, EveryKernelRunsExactlyItsCountedSteps) {
  // 700 steps leave a^n = 0.50, where one step more or less moves the sum by 5e-4 of itself,
  // well above float rounding over 700 contracting steps (about 1e-5).
  constexpr long kSteps = 700;
  for (const FmaKernel& kernel : availableFmaKernels()) {
    SCOPED_TRACE(kernel.name);
    const double expected = closedFormSum(kernel.lanes, kSteps);
    const double got = runFmaChains(kernel.width, kSteps);
    EXPECT_NEAR(got, expected, 1e-4 * expected);
    EXPECT_GT(std::abs(closedFormSum(kernel.lanes, kSteps + 1) - got), 2e-4 * expected);
    EXPECT_GT(std::abs(closedFormSum(kernel.lanes, kSteps - 1) - got), 2e-4 * expected);
  }
}

TEST(FmaPeak, KernelsAreListedNarrowestFirstWithTheBaselineAlways) {
  const std::vector<FmaKernel> kernels = availableFmaKernels();
  ASSERT_FALSE(kernels.empty());
  EXPECT_EQ(kernels.front().width, FmaWidth::k128);
  EXPECT_EQ(kernels.front().lanes, 4);
  for (size_t i = 1; i < kernels.size(); ++i) EXPECT_EQ(kernels[i].lanes, 2 * kernels[i - 1].lanes);
}

TEST(FmaPeak, MeasurementReportsAFiniteRateForTheThreadsAsked) {
  const FmaKernel kernel = availableFmaKernels().front();  // a copy: the list is a temporary
  const FmaPeak peak = measureFmaPeak(kernel, 1, 0.01, 3);
  EXPECT_EQ(peak.threads, 1);
  EXPECT_EQ(peak.trials, 3);
  EXPECT_TRUE(std::isfinite(peak.gflops));
  EXPECT_GT(peak.gflops, 0.0);
}

}  // namespace
}  // namespace isd
