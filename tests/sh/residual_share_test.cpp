// The residual's share of a footprint-filtered envmap (src/sh/residual_share.h): the isotropic
// Gaussian's band attenuation against the kernel's own 2D quadrature, and the share on spectra
// whose answer is known by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "sh/kernel.h"
#include "sh/residual_share.h"

namespace isd::sh {
namespace {

// Funk-Hecke: a zonal kernel scales band l by sqrt(4 pi / (2l+1)) K_l^0, and K_0^0 = 1/sqrt(4 pi)
// for a kernel of integral 1, so g_l = K_l^0 / (sqrt(2l+1) K_0^0). kernelShCoefficients integrates
// the same Gaussian in theta and phi with its own refinement, independently of the 1D rule.
TEST(ResidualShare, AttenuationMatchesTheKernelsCoefficients) {
  for (double sigma : {0.03, 0.1, 0.4}) {
    const int lmax = 24;
    const KernelCoefficients kernel = kernelShCoefficients({sigma, sigma}, lmax);
    const std::vector<double> g = isotropicGaussianAttenuation(sigma, lmax);
    ASSERT_EQ(g.size(), static_cast<size_t>(lmax + 1));
    EXPECT_DOUBLE_EQ(g[0], 1.0);
    const double k00 = kernel.values[shIndex(0, 0)];
    for (int l = 1; l <= lmax; ++l)
      EXPECT_NEAR(g[l], kernel.values[shIndex(l, 0)] / (std::sqrt(2.0 * l + 1.0) * k00), 1e-8)
          << "sigma " << sigma << ", l " << l;
  }
}

// For a narrow Gaussian the sphere's attenuation approaches the heat kernel exp(-l(l+1) sigma^2 / 2)
// (the flat-space Gaussian's Fourier transform at frequency sqrt(l(l+1))); at sigma = 0.01 they
// differ by 6e-6 at most up to l = 120 (measured), far inside 5e-5.
TEST(ResidualShare, NarrowAttenuationIsTheHeatKernel) {
  const double sigma = 0.01;
  const std::vector<double> g = isotropicGaussianAttenuation(sigma, 120);
  for (int l = 0; l <= 120; l += 10)
    EXPECT_NEAR(g[l], std::exp(-l * (l + 1.0) * sigma * sigma / 2.0), 5e-5) << "l " << l;
}

TEST(ResidualShare, SharesOfSpectraKnownByHand) {
  const int lmax = 7, bands = 12;
  const std::vector<double> flat(bands, 1.0);  // no filtering: g_l = 1
  auto only = [&](int band) {
    std::vector<double> e(bands, 0.0);
    e[band] = 2.5;
    return e;
  };
  // A band above L is all residual; a band within L keeps its window's share.
  EXPECT_DOUBLE_EQ(residualShare(only(9), lmax, Window::kHann, flat), 1.0);
  const double h3 = windowFactor(Window::kHann, 3, lmax);
  EXPECT_DOUBLE_EQ(residualShare(only(3), lmax, Window::kHann, flat), (1.0 - h3) * (1.0 - h3));
  EXPECT_DOUBLE_EQ(residualShare(only(3), lmax, Window::kNone, flat), 0.0);
  // Two bands, each seen through its attenuation: (g_9^2 e_9) / (g_2^2 e_2 + g_9^2 e_9).
  std::vector<double> two(bands, 0.0), g(bands, 1.0);
  two[2] = 4.0, two[9] = 1.0, g[2] = 0.9, g[9] = 0.3;
  EXPECT_NEAR(residualShare(two, lmax, Window::kNone, g), 0.09 / (0.81 * 4.0 + 0.09), 1e-15);
}

TEST(ResidualShare, RefusesWhatDoesNotFit) {
  const std::vector<double> e(8, 1.0), g(8, 1.0);
  EXPECT_THROW(residualShare(e, 7, Window::kHann, g), Error);  // no band above L
  EXPECT_THROW(residualShare(e, 3, Window::kHann, std::vector<double>(5, 1.0)), Error);
  EXPECT_THROW(residualShare(std::vector<double>(8, 0.0), 3, Window::kHann, g), Error);
  EXPECT_THROW(isotropicGaussianAttenuation(0.0, 10), Error);
  EXPECT_THROW(isotropicGaussianAttenuation(4.0, 10), Error);
}

}  // namespace
}  // namespace isd::sh
