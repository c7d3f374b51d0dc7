// The mirror-pair direction sets (sh/mirror_pairs.h): their layout, their conditioning against
// the general 2L+1 sets, and that the decomposition on them reproduces a kernel's every SH
// coefficient (the odd and sine terms it drops are zero by the kernel's symmetry).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "sh/decomposition.h"
#include "sh/directions.h"
#include "sh/kernel.h"
#include "sh/mirror_pairs.h"
#include "sh/sh_basis.h"
#include "sh/sh_eval.h"

namespace isd::sh {
namespace {

double worst(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

TEST(MirrorPairs, LayoutAndCount) {
  for (int lmax = 0; lmax <= 40; ++lmax) {
    const std::vector<Vec3> d = mirrorPairDirections(lmax);
    ASSERT_EQ(static_cast<int>(d.size()), mirrorPairDirectionCount(lmax)) << "L=" << lmax;
    ASSERT_EQ(static_cast<int>(d.size()), directionCount(lmax, DirectionUsage::kMirrorPairs));
    EXPECT_TRUE(isMirrorPairSet(d, lmax)) << "L=" << lmax;
  }
  EXPECT_EQ(mirrorPairDirectionCount(15), 15);
  EXPECT_EQ(mirrorPairDirectionCount(16), 17);
  std::vector<Vec3> broken = mirrorPairDirections(7);
  broken[2].x += 1e-6;  // no longer the mirror image of broken[1]
  EXPECT_FALSE(isMirrorPairSet(broken, 7));
  EXPECT_FALSE(isMirrorPairSet(mirrorPairDirections(7), 8));
}

// Half the directions and still better conditioned than the general sets (10.3 at L = 15, 23.6 at
// 30 and 32.1 at 40, docs/math.md): the bounds here are those general sets' own figures, computed.
TEST(MirrorPairs, ConditionBetterThanTheGeneralSets) {
  for (int lmax : {5, 15, 30, 40}) {
    const double pairs = worst(mirrorPairConditionNumbers(mirrorPairDirections(lmax), lmax));
    const double general = worst(bandConditionNumbers(directionSet(lmax), lmax, DirectionUsage::kMinimumNorm));
    std::printf("L = %d: mirror pairs (%d directions) worst cond %.2f, general set (%d) %.2f\n", lmax,
                mirrorPairDirectionCount(lmax), pairs, 2 * lmax + 1, general);
    EXPECT_LT(pairs, general) << "L=" << lmax;
  }
}

TEST(MirrorPairs, DeterministicFromTheSeed) {
  const std::vector<Vec3> a = buildMirrorPairDirections(11, 5, 300), b = buildMirrorPairDirections(11, 5, 300);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].z, b[i].z);
  }
}

// The lobes rebuild every coefficient of the kernel, K_l^k = sum_m w_{l,m} y_l^k(d_m) (w = pi_l
// lambda, so pi_l y_l^k(d) / pi_l), including the terms the solve never reads, which must come out
// zero: a pair's mean lobe has no odd or sine part.
TEST(MirrorPairs, LobesReproduceTheKernelExactly) {
  for (int lmax : {4, 15, 30}) {
    const ZonalSolver solver(mirrorPairDirections(lmax), lmax, DirectionUsage::kMirrorPairs);
    for (const KernelShape shape : {KernelShape{0.02, 0.02}, KernelShape{0.15, 0.05}, KernelShape{1.2, 0.1}}) {
      const std::vector<double> kernel = kernelShCoefficients(shape, lmax, 1e-10, true).values;
      const ZonalWeights w = solver.solve(kernel);
      ASSERT_EQ(w.directions, mirrorPairDirectionCount(lmax));
      std::vector<double> rebuilt(kernel.size(), 0.0);
      const ShEvaluator<double> evaluator(lmax);
      std::vector<double> y(evaluator.count());
      for (int m = 0; m < w.directions; ++m) {
        const Vec3& d = solver.directions()[m];
        evaluator.evaluate(d.x, d.y, d.z, y.data());
        for (int l = 0; l <= lmax; ++l)
          for (int k = -l; k <= l; ++k) rebuilt[shIndex(l, k)] += w.at(l, m) * y[shIndex(l, k)];
      }
      for (size_t i = 0; i < kernel.size(); ++i)
        ASSERT_NEAR(rebuilt[i], kernel[i], 1e-11 * kernel[0]) << "L=" << lmax << " index " << i;
    }
  }
}

// A kernel without the symmetry would lose its odd and sine terms: refused, not dropped.
TEST(MirrorPairs, AsymmetricKernelIsRefused) {
  const ZonalSolver solver(mirrorPairDirections(6), 6, DirectionUsage::kMirrorPairs);
  std::vector<double> kernel = deltaKernelCoefficients(6);
  EXPECT_NO_THROW(solver.solve(kernel));
  kernel[shIndex(3, -2)] = 0.01;
  EXPECT_THROW(solver.solve(kernel), isd::Error);
  EXPECT_THROW(ZonalSolver(directionSet(6), 6, DirectionUsage::kMirrorPairs), isd::Error);
}

}  // namespace
}  // namespace isd::sh
