// The shipped direction sets: conditioning targets (issue 3), no (near-)antipodal pairs,
// reproducibility from the seed, and the condition-number routine itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sh/directions.h"
#include "sh/linear_algebra.h"

namespace isd::sh {
namespace {

double worst(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

// Targets for the shipped set, max over bands, minimum-norm usage: 35 at L = 15, 80 at L = 30,
// 160 at L = 80 (issue 3). The shipped sets measure 10.3, 23.6 and 79.9.
TEST(Directions, ShippedSetsMeetConditioningTargets) {
  EXPECT_LE(worst(bandConditionNumbers(shippedDirections(15), 15, DirectionUsage::kMinimumNorm)), 35.0);
  EXPECT_LE(worst(bandConditionNumbers(shippedDirections(30), 30, DirectionUsage::kMinimumNorm)), 80.0);
  EXPECT_LE(worst(bandConditionNumbers(shippedDirections(80), 80, DirectionUsage::kMinimumNorm)), 160.0);
  for (int l = 1; l <= kShippedContiguousDegree; ++l)
    ASSERT_LE(worst(bandConditionNumbers(shippedDirections(l), l, DirectionUsage::kMinimumNorm)), 60.0) << "L=" << l;
}

// Every shipped set is unit length, and no direction is within 0.25 of the mean spacing of the
// antipode of another (the construction's exclusion cap, background.md section 2).
TEST(Directions, ShippedSetsAreUnitAndFarFromAntipodal) {
  for (int l : shippedDegrees()) {
    const std::vector<Vec3> d = shippedDirections(l);
    ASSERT_EQ(static_cast<int>(d.size()), 2 * l + 1);
    for (const Vec3& v : d) ASSERT_NEAR(length(v), 1.0, 1e-15);
    if (l > 0) {
      const double spacing = std::sqrt(4.0 * 3.141592653589793 / (2 * l + 1));
      EXPECT_GT(minimumAntipodalSeparation(d), 0.24 * spacing) << "L=" << l;
    }
  }
}

// The data file is what the generator makes from the seed (small L: fast enough for a test).
TEST(Directions, ShippedDataIsReproducibleFromTheSeed) {
  for (int l : {3, 7}) {
    const std::vector<Vec3> built = buildDirectionSet(l, kShippedDirectionSeed, kShippedPolishIterations);
    const std::vector<Vec3> shipped = shippedDirections(l);
    for (size_t i = 0; i < built.size(); ++i) {
      ASSERT_NEAR(built[i].x, shipped[i].x, 1e-12);
      ASSERT_NEAR(built[i].y, shipped[i].y, 1e-12);
      ASSERT_NEAR(built[i].z, shipped[i].z, 1e-12);
    }
  }
}

// The known failure modes are detected: Fibonacci sets are singular for odd L (background.md
// section 2), an explicit antipodal pair is singular, and random sets condition worse.
TEST(Directions, SymmetricAndAntipodalSetsAreSingular) {
  EXPECT_GT(worst(bandConditionNumbers(fibonacciDirections(2 * 5 + 1), 5, DirectionUsage::kSquarePrefix)), 1e6);
  std::vector<Vec3> antipodal = shippedDirections(4);
  antipodal[8] = -1.0 * antipodal[3];
  EXPECT_GT(conditionNumber(zonalMatrix(antipodal, 4, 9)), 1e6);
  EXPECT_GT(worst(bandConditionNumbers(randomDirections(31, 1), 15, DirectionUsage::kMinimumNorm)),
            worst(bandConditionNumbers(shippedDirections(15), 15, DirectionUsage::kMinimumNorm)));
}

// Eigenvalues of Q diag(v) Q^T with a random orthogonal Q (Gram-Schmidt of a random matrix).
TEST(LinearAlgebra, SymmetricEigenvaluesOfAKnownSpectrum) {
  const int n = 23;
  std::mt19937 rng(4);
  std::normal_distribution<double> normal;
  Matrix q(n, n);
  for (double& v : q.data) v = normal(rng);
  for (int c = 0; c < n; ++c) {
    for (int p = 0; p < c; ++p) {
      double d = 0.0;
      for (int r = 0; r < n; ++r) d += q(r, c) * q(r, p);
      for (int r = 0; r < n; ++r) q(r, c) -= d * q(r, p);
    }
    double norm = 0.0;
    for (int r = 0; r < n; ++r) norm += q(r, c) * q(r, c);
    for (int r = 0; r < n; ++r) q(r, c) /= std::sqrt(norm);
  }
  std::vector<double> spectrum(n);
  for (int i = 0; i < n; ++i) spectrum[i] = std::pow(1.7, i - 11);  // spread over 1e5
  Matrix a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) a(i, j) += q(i, k) * spectrum[k] * q(j, k);
  const std::vector<double> computed = symmetricEigenvalues(a);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(computed[i], spectrum[i], 1e-12 * spectrum.back()) << i;
}

}  // namespace
}  // namespace isd::sh
