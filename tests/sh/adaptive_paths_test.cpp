// Adaptive ISD paths (src/sh/adaptive_paths.h): the error model against the exact kernel
// integral, and the path table's choices.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "sh/adaptive_paths.h"
#include "sh/reference.h"

namespace isd::sh {
namespace {

// A grey envmap whose band norms fall like 1/(1 + l) (the slope of measured HDR envmaps, whose
// power spectra fall like l^-2), random within each band, Hann-windowed.
ShCoefficientsRGB decayingEnvironment(int lmax, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  ShCoefficientsRGB env(lmax, Window::kNone);
  env.rgb[0] = {4.0, 4.0, 4.0};
  for (int l = 1; l <= lmax; ++l) {
    std::vector<double> band(2 * l + 1);
    double norm = 0.0;
    for (double& v : band) {
      v = normal(rng);
      norm += v * v;
    }
    for (int k = -l; k <= l; ++k) {
      const double v = band[k + l] * 4.0 / (1.0 + l) / std::sqrt(norm);
      env.rgb[l * (l + 1) + k] = {v, v, v};
    }
  }
  return applyWindow(env, Window::kHann);
}

Vec3 rotated(const Rotation& r, double a, double b) {
  // Azimuthal-equidistant tangent coordinates (a, b) -> direction (the kernel's own coordinates).
  const double t = std::sqrt(a * a + b * b);
  if (t == 0.0) return r.centre;
  const double s = std::sin(t) / t;
  return r.apply({a * s, b * s, std::cos(t)});
}

double cubature(const ShCoefficientsRGB& env, const Rotation& r, double s1, double s2) {
  const double step = std::sqrt(3.0);
  double sum = evaluateExpansion(env, r.centre)[0] / 3.0;
  for (double sign : {-1.0, 1.0}) {
    sum += evaluateExpansion(env, rotated(r, sign * step * s1, 0.0))[0] / 6.0;
    sum += evaluateExpansion(env, rotated(r, 0.0, sign * step * s2))[0] / 6.0;
  }
  return sum;
}

ShCoefficientsRGB truncated(const ShCoefficientsRGB& env, int degree) {
  ShCoefficientsRGB out(degree, env.window);
  for (size_t i = 0; i < out.rgb.size(); ++i) out.rgb[i] = env.rgb[i];
  return out;
}

struct MeasuredError {
  double rms = 0;  // over random kernel orientations, relative to the mean radiance
};

template <typename Approximation>
MeasuredError measure(const ShCoefficientsRGB& env, KernelShape shape, Approximation approximation) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const double mean_radiance = env.rgb[0][0] / std::sqrt(4.0 * M_PI);
  double sum = 0.0;
  const int samples = 12;
  for (int i = 0; i < samples; ++i) {
    const Rotation r = rotationFromCentreAndMajor({normal(rng), normal(rng), normal(rng)},
                                                  {normal(rng), normal(rng), normal(rng)});
    const double exact = bruteForceIntegral(shape, r, env, 1)[0];
    const double error = approximation(r) - exact;
    sum += error * error;
  }
  return {std::sqrt(sum / samples) / mean_radiance};
}

// The estimate tracks the measured RMS error of each path: never below it by more than the
// plane-wave model's slack (so a path within tolerance by the estimate is within ~1.3x of it),
// and not uselessly pessimistic (within 10x: it sums band errors at their worst wave direction,
// so it behaves like a bound, measured 1.3-7x above the RMS), over narrow, medium, thin and
// round kernels.
TEST(AdaptivePaths, ErrorModelTracksTheExactIntegral) {
  const ShCoefficientsRGB env = decayingEnvironment(15, 3);
  const std::vector<double> beta = bandWeights(env);
  for (KernelShape shape : {KernelShape{0.01, 0.002}, KernelShape{0.06, 0.006}, KernelShape{0.05, 0.05},
                            KernelShape{0.12, 0.03}}) {
    const double s1 = shape.sigma_major, s2 = shape.sigma_minor;
    const double delta_estimate = deltaPathError(s1, s2, beta);
    const MeasuredError delta = measure(env, shape, [&](const Rotation& r) { return evaluateExpansion(env, r.centre)[0]; });
    EXPECT_LE(delta.rms, 1.3 * delta_estimate) << s1 << " " << s2;
    EXPECT_GE(delta.rms, 0.1 * delta_estimate) << s1 << " " << s2;

    const double cubature_estimate = cubaturePathError(s1, s2, beta);
    const MeasuredError five = measure(env, shape, [&](const Rotation& r) { return cubature(env, r, s1, s2); });
    EXPECT_LE(five.rms, 1.3 * cubature_estimate + 1e-6) << s1 << " " << s2;
    EXPECT_LT(cubature_estimate, delta_estimate) << s1 << " " << s2;  // the rule is a refinement

    const ShCoefficientsRGB low = truncated(env, 7);
    const double truncation_estimate = truncationError(s1, s2, 7, beta);
    const MeasuredError cut = measure(env, shape, [&](const Rotation& r) { return bruteForceIntegral(shape, r, low, 1)[0]; });
    EXPECT_LE(cut.rms, 1.3 * truncation_estimate + 1e-9) << s1 << " " << s2;
  }
}

TEST(AdaptivePaths, ConstantEnvironmentTakesTheDeltaPathEverywhere) {
  ShCoefficientsRGB env(15, Window::kHann);
  env.rgb[0] = {2.0, 1.0, 0.5};
  const AdaptivePathTable table = buildAdaptivePathTable(env, {});
  for (uint32_t path : table.path) ASSERT_EQ(path, kPathDelta);
}

// The choices: narrow kernels take the delta path, tolerance 0 forces full ISD on every
// kernel that the delta cannot represent exactly, a wider kernel never takes a cheaper path than
// a narrower one of the same aspect, and each cell's path is within tolerance at its corners.
TEST(AdaptivePaths, TableChoosesCheapestPathWithinTolerance) {
  const ShCoefficientsRGB env = decayingEnvironment(15, 5);
  const AdaptivePathTable table = buildAdaptivePathTable(env, {});
  const uint32_t full = kPathIsdBase + static_cast<uint32_t>(table.bucket_degrees.size() - 1);
  EXPECT_EQ(table.bucket_degrees.back(), 15);
  EXPECT_EQ(table.lookup(1e-5, 1e-6), kPathDelta);
  EXPECT_EQ(table.lookup(0.2, 0.01), full);  // wide and thin: neither delta, cubature nor a cut
  const std::vector<double> beta = bandWeights(env);
  for (int j = 0; j < table.params.aspect_count; ++j)
    for (int i = 1; i < table.params.sigma_count; ++i) {
      const uint32_t narrow = table.path[j * table.params.sigma_count + i - 1];
      const uint32_t wide = table.path[j * table.params.sigma_count + i];
      if (narrow == kPathDelta || narrow == kPathCubature) {
        EXPECT_GE(wide, narrow) << i << "," << j;
      }
    }
  // A wide isotropic kernel drops high bands: the ladder is used.
  EXPECT_LT(table.lookup(0.5, 0.45), full);
  EXPECT_LE(truncationError(0.5, 0.45, table.bucket_degrees[table.lookup(0.5, 0.45) - kPathIsdBase], beta), 0.01);

  AdaptivePathParams exact;
  exact.tolerance = 0.0;
  const AdaptivePathTable strict = buildAdaptivePathTable(env, exact);
  EXPECT_EQ(strict.lookup(0.01, 0.005), full);
  EXPECT_EQ(strict.lookup(0.3, 0.2), full);
}

TEST(AdaptivePaths, PathCostsAndLadder) {
  EXPECT_EQ(isdBucketDegrees(15), (std::vector<int>{2, 4, 7, 11, 15}));
  EXPECT_EQ(isdBucketDegrees(2), (std::vector<int>{2}));
  EXPECT_EQ(isdBucketDegrees(40), (std::vector<int>{2, 4, 7, 11, 15, 22, 30, 40}));
  const AdaptivePathTable table = buildAdaptivePathTable(decayingEnvironment(15, 1), {});
  EXPECT_EQ(pathCost(kPathDelta, table), 256.0);
  EXPECT_EQ(pathCost(kPathCubature, table), 5.0 * 256.0);
  // Full ISD at L = 15 on the default mirror-pair set: 2 * 7 + 1 = 15 directions of 256 basis functions.
  EXPECT_EQ(pathCost(kPathIsdBase + 4, table), 15.0 * 256.0);
  EXPECT_THROW(buildAdaptivePathTable(decayingEnvironment(3, 1), AdaptivePathParams{-1.0}), isd::Error);
}

}  // namespace
}  // namespace isd::sh
