// The FMA yardstick counts only work it does: each kernel's result equals the closed form of its
// chains after exactly the counted steps, so a kernel that skipped or merged steps fails.
#include <gtest/gtest.h>

#include <cmath>

#include "core/fma_peak.h"

namespace isd {
namespace {

double closedFormSum(int lanes, long steps) {
  return fmaChainsClosedFormSum(kFmaA, kFmaB, kFmaChains * lanes, steps);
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

TEST(FmaPeak, ClosedFormStartsAtTheStartsAndEndsAtTheFixedPoint) {
  // No steps: the starts i / count sum to (count - 1) / 2; many steps: every lane at b / (1 - a) = 2.
  EXPECT_NEAR(fmaChainsClosedFormSum(kFmaA, kFmaB, 96, 0), 47.5, 1e-6);  // the starts are floats
  EXPECT_NEAR(fmaChainsClosedFormSum(kFmaA, kFmaB, 96, 1L << 20), 192.0, 1e-6);
  // One step by hand: a x + b per lane.
  double by_hand = 0.0;
  for (int i = 0; i < 4; ++i) by_hand += double(kFmaA) * (i / 4.0) + double(kFmaB);
  EXPECT_NEAR(fmaChainsClosedFormSum(kFmaA, kFmaB, 4, 1), by_hand, 1e-9);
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
