// The anisotropic spherical Gaussian and its SH coefficients: normalisation checked by an
// independent quadrature, convergence, the even symmetry, and the isotropic heat-kernel limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "sh/kernel.h"
#include "sh/sh_basis.h"
#include "sh/sh_projection.h"

namespace isd::sh {
namespace {

constexpr double kPi = std::numbers::pi;

// Z by a rule unrelated to the kernel code's: Fejer's first rule in cos t over the whole sphere
// (rowWeights) times the trapezoid rule in phi, on a fine grid.
double independentNormalisation(const KernelShape& shape, int rows, int columns) {
  const std::vector<double> w = rowWeights(rows, RowQuadrature::kFejer);
  double total = 0.0;
  for (int i = 0; i < rows; ++i) {
    const double theta = kPi * (i + 0.5) / rows;
    for (int j = 0; j < columns; ++j) {
      const double phi = 2.0 * kPi * j / columns;
      total += w[i] * (2.0 * kPi / columns) *
               kernelUnnormalised(shape, {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  }
  return total;
}

// Unit integral: Z from the coefficient quadrature matches an independent full-sphere rule
// (8192 rows resolve a sigma = 0.2 Gaussian to far below 1e-9 relative).
TEST(Kernel, NormalisationMatchesIndependentQuadrature) {
  for (const KernelShape shape : {KernelShape{0.6, 0.2}, KernelShape{2.0, 1.0}, KernelShape{0.25, 0.25}}) {
    const KernelCoefficients k = kernelShCoefficients(shape, 4);
    EXPECT_NEAR(k.normalisation / independentNormalisation(shape, 4096, 1024), 1.0, 1e-9)
        << shape.sigma_major << " " << shape.sigma_minor;
    EXPECT_NEAR(k.values[0], 1.0 / std::sqrt(4.0 * kPi), 1e-15);
  }
  // Small widths: Z -> 2 pi s1 s2 (flat-plane Gaussian), to O(sigma^2).
  const KernelCoefficients small = kernelShCoefficients({0.01, 0.004}, 2);
  EXPECT_NEAR(small.normalisation / (2.0 * kPi * 0.01 * 0.004), 1.0, 1e-4);
}

// Converged to 1e-10: the returned coefficients agree with a computation asked for 1e-13.
TEST(Kernel, CoefficientsConvergeTo1e10) {
  const KernelShape shape{0.3, 0.03};
  const KernelCoefficients k = kernelShCoefficients(shape, 15);
  EXPECT_LE(k.convergence, 1e-10);
  const KernelCoefficients tight = kernelShCoefficients(shape, 15, 1e-13);
  for (size_t i = 0; i < k.values.size(); ++i) ASSERT_NEAR(k.values[i], tight.values[i], 1e-10) << i;
}

// Even in a and b: computed on a phi grid that is NOT mirror-symmetric, every sin (k < 0) and
// odd-k coefficient still vanishes (to quadrature accuracy, 1e-12), and the surviving even
// ones match the symmetric fast path.
TEST(Kernel, OnlyEvenCosineCoefficientsSurvive) {
  for (const KernelShape shape : {KernelShape{0.5, 0.1}, KernelShape{1.9, 0.6}}) {
    const KernelCoefficients full = kernelShCoefficients(shape, 12, 1e-11, true);
    const KernelCoefficients fast = kernelShCoefficients(shape, 12);
    EXPECT_LT(full.odd_residual, 1e-12);
    for (size_t i = 0; i < fast.values.size(); ++i) ASSERT_NEAR(full.values[i], fast.values[i], 1e-10) << i;
    // And the kernel function itself is even in both tangent coordinates.
    const Vec3 p = normalize({0.3, 0.2, 0.9});
    const double v = kernelUnnormalised(shape, p);
    EXPECT_DOUBLE_EQ(kernelUnnormalised(shape, {-p.x, p.y, p.z}), v);
    EXPECT_DOUBLE_EQ(kernelUnnormalised(shape, {p.x, -p.y, p.z}), v);
    EXPECT_GT(kernelUnnormalised(shape, {p.x, p.y, p.z}), kernelUnnormalised(shape, {p.y, p.x, p.z}));  // +x is major
  }
}

// Isotropic and narrow: K_l^0 ~ sqrt((2l+1)/4pi) exp(-l(l+1) sigma^2/2) (the spherical heat
// kernel to O(sigma^4 l^4)), and the k != 0 terms vanish. Tolerance 2e-4: (l(l+1) sigma^2)^2/8
// at l = 10, sigma = 0.05.
TEST(Kernel, IsotropicLimitIsTheHeatKernel) {
  const double sigma = 0.05;
  const KernelCoefficients k = kernelShCoefficients({sigma, sigma}, 10);
  for (int l = 0; l <= 10; ++l) {
    EXPECT_NEAR(k.values[shIndex(l, 0)] / bandMagnitude(l), std::exp(-l * (l + 1) * sigma * sigma / 2.0), 2e-4) << l;
    for (int m = 2; m <= l; m += 2) EXPECT_NEAR(k.values[shIndex(l, m)], 0.0, 1e-12);
  }
}

TEST(Kernel, RejectsBadShapes) {
  EXPECT_THROW(validateKernelShape({std::nan(""), 0.1}), isd::Error);
  EXPECT_THROW(validateKernelShape({0.1, -0.1}), isd::Error);
  EXPECT_THROW(validateKernelShape({0.1, 0.2}), isd::Error);
  EXPECT_THROW(validateKernelShape({0.0, 0.0}), isd::Error);
  EXPECT_NO_THROW(validateKernelShape({3.0, 0.01}));
}

}  // namespace
}  // namespace isd::sh
