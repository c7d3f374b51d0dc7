// Equirect projection and reconstruction: exactness on band-limited maps (Fejer rule), the
// white furnace, the world <-> SH orientation of docs/conventions.md, and windows.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "sh/sh_eval.h"
#include "sh/sh_projection.h"
#include "sh/window.h"

namespace isd::sh {
namespace {

constexpr double kPi = std::numbers::pi;

// World direction of texel centre (column j, row i), written from docs/conventions.md
// u = 0.5 + atan2(d.x, -d.z)/(2 pi), v = acos(d.y)/pi, independently of the library.
void worldDirection(int j, int i, int width, int height, double d[3]) {
  const double u = (j + 0.5) / width, v = (i + 0.5) / height;
  const double azimuth = 2.0 * kPi * (u - 0.5);
  d[0] = std::sin(kPi * v) * std::sin(azimuth);
  d[1] = std::cos(kPi * v);
  d[2] = -std::sin(kPi * v) * std::cos(azimuth);
}

ShCoefficientsRGB randomCoefficients(int lmax, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  ShCoefficientsRGB c(lmax, Window::kNone);
  for (auto& rgb : c.rgb)
    for (double& v : rgb) v = uniform(rng);
  return c;
}

// Project(reconstruct(e)) == e for band-limited e when W, H >= 2L+1 (Fejer's rule and the
// trapezoid rule are exact there). The only loss is the float texel storage of ImageRGB: each
// texel is rounded by <= 2^-24 relative, so coefficients move by < 1e-6 of the largest |E|.
TEST(ShProjection, BandLimitedRoundTripIsExact) {
  constexpr int kLmax = 12;
  const ShCoefficientsRGB original = randomCoefficients(kLmax, 11);
  const ImageRGB image = reconstructEquirect(original, 4 * kLmax + 2, 2 * kLmax + 3);
  float largest = 0.0f;
  for (float v : image.texels) largest = std::max(largest, std::abs(v));
  const ShCoefficientsRGB projected = projectEquirect(image, kLmax, RowQuadrature::kFejer, 2);
  for (size_t i = 0; i < original.rgb.size(); ++i)
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(projected.rgb[i][c], original.rgb[i][c], 1e-6 * largest) << "index " << i;
}

// Reconstruction is the plain SH sum at texel centres (checked point-wise against ShEvaluator).
TEST(ShProjection, ReconstructionEqualsPointwiseExpansion) {
  constexpr int kLmax = 9;
  const ShCoefficientsRGB c = randomCoefficients(kLmax, 5);
  const int width = 40, height = 17;
  const ImageRGB image = reconstructEquirect(c, width, height);
  for (int i = 0; i < height; i += 4)
    for (int j = 0; j < width; j += 7) {
      double d[3];
      worldDirection(j, i, width, height, d);
      const Vec3 s = {-d[2], -d[0], d[1]};  // conventions.md: s = (-d.z, -d.x, d.y)
      const auto expected = evaluateExpansion(c, s);
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(image.at(j, i)[ch], expected[ch], 2e-6 * (1 + std::abs(expected[ch])));
    }
}

// White furnace: a constant map has e_0^0 = c sqrt(4 pi) and nothing else (exact under Fejer).
TEST(ShProjection, ConstantMapGivesOnlyBandZero) {
  ImageRGB image(64, 32);
  for (size_t i = 0; i < image.texels.size(); i += 3) {
    image.texels[i] = 1.0f;
    image.texels[i + 1] = 0.5f;
    image.texels[i + 2] = 2.0f;
  }
  const ShCoefficientsRGB c = projectEquirect(image, 15);
  const double root = std::sqrt(4.0 * kPi);
  EXPECT_NEAR(c.rgb[0][0], root, 1e-13);
  EXPECT_NEAR(c.rgb[0][1], 0.5 * root, 1e-13);
  EXPECT_NEAR(c.rgb[0][2], 2.0 * root, 1e-13);
  for (size_t i = 1; i < c.rgb.size(); ++i)
    for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(c.rgb[i][ch], 0.0, 1e-13) << "index " << i;
}

// Orientation: maps equal to the world components d.y, d.x, d.z project onto exactly one band-1
// function each: d.y = s_z -> y_1^0, d.x = -s_y -> -y_1^-1, d.z = -s_x -> -y_1^1, with
// coefficient sqrt(4 pi/3) (since s_z = sqrt(4 pi/3) y_1^0).
TEST(ShProjection, WorldAxesLandOnTheDocumentedBandOneFunctions) {
  const int width = 48, height = 24;
  ImageRGB image(width, height);
  for (int i = 0; i < height; ++i)
    for (int j = 0; j < width; ++j) {
      double d[3];
      worldDirection(j, i, width, height, d);
      image.at(j, i)[0] = float(d[1]);
      image.at(j, i)[1] = float(d[0]);
      image.at(j, i)[2] = float(d[2]);
    }
  const ShCoefficientsRGB c = projectEquirect(image, 2);
  const double a = std::sqrt(4.0 * kPi / 3.0);
  const double tolerance = 1e-6;  // float texel storage, as above
  for (int i = 0; i < shCount(2); ++i) {
    EXPECT_NEAR(c.rgb[i][0], i == shIndex(1, 0) ? a : 0.0, tolerance) << i;
    EXPECT_NEAR(c.rgb[i][1], i == shIndex(1, -1) ? -a : 0.0, tolerance) << i;
    EXPECT_NEAR(c.rgb[i][2], i == shIndex(1, 1) ? -a : 0.0, tolerance) << i;
  }
}

// Both row rules integrate a constant exactly (total weight 2 over cos t in [-1, 1]); Fejer is
// also exact for cos^2 t (degree 2), which the area rule only approximates to O(1/H^2).
TEST(ShProjection, RowWeights) {
  for (RowQuadrature rule : {RowQuadrature::kFejer, RowQuadrature::kArea}) {
    const std::vector<double> w = rowWeights(37, rule);
    double total = 0.0;
    for (double v : w) total += v;
    EXPECT_NEAR(total, 2.0, 1e-14);
  }
  const std::vector<double> w = rowWeights(37, RowQuadrature::kFejer);
  double second = 0.0;
  for (int i = 0; i < 37; ++i) second += w[i] * std::pow(std::cos(kPi * (i + 0.5) / 37), 2);
  EXPECT_NEAR(second, 2.0 / 3.0, 1e-14);
}

TEST(ShProjection, WindowsScaleBandsAsDocumented) {
  EXPECT_DOUBLE_EQ(windowFactor(Window::kHann, 0, 15), 1.0);
  EXPECT_NEAR(windowFactor(Window::kHann, 8, 15), 0.5, 1e-15);  // cos(pi/2) = 0 at l = (L+1)/2
  EXPECT_NEAR(windowFactor(Window::kLanczos, 8, 15), 2.0 / kPi, 1e-15);
  EXPECT_DOUBLE_EQ(windowFactor(Window::kNone, 15, 15), 1.0);
  const ShCoefficientsRGB c = randomCoefficients(6, 2);
  const ShCoefficientsRGB w = applyWindow(c, Window::kHann);
  EXPECT_EQ(w.window, Window::kHann);
  EXPECT_NEAR(w.rgb[shIndex(3, -2)][1], c.rgb[shIndex(3, -2)][1] * windowFactor(Window::kHann, 3, 6), 1e-15);
  EXPECT_THROW(applyWindow(w, Window::kLanczos), isd::Error);  // never window twice
  EXPECT_EQ(parseWindow("lanczos"), Window::kLanczos);
  EXPECT_THROW(parseWindow("hamming"), isd::Error);
}

TEST(ShProjection, RejectsNonFiniteTexelsAndEmptyImages) {
  ImageRGB image(8, 4);
  image.at(3, 2)[1] = std::nanf("");
  EXPECT_THROW(projectEquirect(image, 2), isd::Error);
  EXPECT_THROW(projectEquirect(ImageRGB(), 2), isd::Error);
}

}  // namespace
}  // namespace isd::sh
