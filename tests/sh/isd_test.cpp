// The ISD integral: white furnace, ISD = brute force in double, invariance under a joint
// rotation of kernel and environment, the sigma -> 0 limit, and frame validation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "sh/decomposition.h"
#include "sh/frame.h"
#include "sh/kernel.h"
#include "sh/reference.h"
#include "sh/sh_eval.h"

namespace isd::sh {
namespace {

constexpr double kPi = std::numbers::pi;

// An environment that is a sum of band-limited zonal lobes f(c_j . s), f(t) = sum_l beta_l P_l(t)
// around axes c_j: its coefficients are e_l^k = sum_j alpha_j beta_l (4 pi/(2l+1)) y_l^k(c_j)
// (addition theorem), so rotating the environment by Q is exactly c_j -> Q c_j.
struct LobeEnvironment {
  std::vector<Vec3> axes;
  std::vector<std::array<double, 3>> amplitudes;
  ShCoefficientsRGB coefficients(int lmax, const Rotation* rotate = nullptr) const {
    ShCoefficientsRGB env(lmax, Window::kNone);
    env.rgb[0] = {3.0 * std::sqrt(4.0 * kPi), 2.0 * std::sqrt(4.0 * kPi), 1.0 * std::sqrt(4.0 * kPi)};  // positive mean
    for (size_t j = 0; j < axes.size(); ++j) {
      const Vec3 c = rotate ? rotate->apply(axes[j]) : axes[j];
      const std::vector<double> y = evaluateSh(lmax, c.x, c.y, c.z);
      for (int l = 0; l <= lmax; ++l) {
        const double beta = 1.0 / (1.0 + l);
        for (int k = -l; k <= l; ++k)
          for (int ch = 0; ch < 3; ++ch)
            env.rgb[shIndex(l, k)][ch] += amplitudes[j][ch] * beta * (4.0 * kPi / (2.0 * l + 1.0)) * y[shIndex(l, k)];
      }
    }
    return env;
  }
};

LobeEnvironment randomLobes(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  LobeEnvironment e;
  for (int j = 0; j < 5; ++j) {
    e.axes.push_back(normalize({normal(rng), normal(rng), normal(rng)}));
    e.amplitudes.push_back({normal(rng), normal(rng), normal(rng)});
  }
  return e;
}

Rotation randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return rotationFromCentreAndMajor({normal(rng), normal(rng), normal(rng)}, {normal(rng), normal(rng), normal(rng)});
}

ZonalWeights decompose(const KernelShape& shape, int lmax) {
  const ZonalSolver solver(directionsFor(lmax, kDefaultUsage), lmax, kDefaultUsage);
  return solver.solve(kernelShCoefficients(shape, lmax).values);
}

// |mean radiance| of a channel, the scale errors are measured against.
double meanRadiance(const ShCoefficientsRGB& env, int c) { return std::abs(env.rgb[0][c]) / std::sqrt(4.0 * kPi); }

const KernelShape kShapes[] = {{0.02, 0.02}, {0.15, 0.05}, {0.6, 0.6}, {1.2, 0.1}};

// White furnace: a constant environment (only e_0^0) integrates to that constant for every
// kernel and rotation, every usage (sum_m w_{0,m} = 1 exactly up to rounding: 1e-13).
TEST(Isd, WhiteFurnace) {
  std::mt19937 rng(8);
  for (DirectionUsage usage :
       {DirectionUsage::kMinimumNorm, DirectionUsage::kSquarePrefix, DirectionUsage::kMirrorPairs}) {
    const ZonalSolver solver(directionsFor(15, usage), 15, usage);
    ShCoefficientsRGB env(15, Window::kNone);
    env.rgb[0] = {0.7 * std::sqrt(4.0 * kPi), 1.0 * std::sqrt(4.0 * kPi), 2.5 * std::sqrt(4.0 * kPi)};
    for (const KernelShape& shape : kShapes) {
      const ZonalWeights w = solver.solve(kernelShCoefficients(shape, 15).values);
      for (int r = 0; r < 3; ++r) {
        const auto value = isdIntegral(w, solver.directions(), env, randomRotation(rng));
        EXPECT_NEAR(value[0], 0.7, 1e-13);
        EXPECT_NEAR(value[1], 1.0, 1e-13);
        EXPECT_NEAR(value[2], 2.5, 1e-13);
      }
    }
  }
}

// ISD = brute force in double to 1e-8 (issue 3) relative to the mean radiance. The measured
// agreement is ~1e-13 (docs/stability.md), the slack covers quadrature of the brute force.
TEST(Isd, EqualsBruteForceInDouble) {
  std::mt19937 rng(9);
  for (int lmax : {5, 15}) {
    const ShCoefficientsRGB env = randomLobes(lmax).coefficients(lmax);
    for (const KernelShape& shape : kShapes) {
      const ZonalWeights w = decompose(shape, lmax);
      const Rotation rotation = randomRotation(rng);
      const auto isd = isdIntegral(w, directionsFor(lmax, kDefaultUsage), env, rotation);
      const auto brute = bruteForceIntegral(shape, rotation, env);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(isd[c], brute[c], 1e-8 * meanRadiance(env, c))
            << "L=" << lmax << " sigma " << shape.sigma_major << "," << shape.sigma_minor;
    }
  }
}

// Float ISD (the GPU's arithmetic) stays within 1e-4 of brute force at L = 15: the float
// budget of background.md section 2 (1.3e-4 worst for a cond ~30 set; the mirror-pair set is cond 4.9).
TEST(Isd, FloatEvaluationWithinBudget) {
  std::mt19937 rng(10);
  const ShCoefficientsRGB env = randomLobes(3).coefficients(15);
  for (const KernelShape& shape : kShapes) {
    const ZonalWeights w = decompose(shape, 15);
    const Rotation rotation = randomRotation(rng);
    const auto value = isdIntegralFloat(w, directionsFor(15, kDefaultUsage), env, rotation);
    const auto brute = bruteForceIntegral(shape, rotation, env);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(value[c], brute[c], 1e-4 * meanRadiance(env, c));
  }
}

// Rotating kernel and environment together (R -> Q R, c_j -> Q c_j) leaves the integral
// unchanged, to rounding (1e-12 of the mean).
TEST(Isd, JointRotationLeavesTheIntegralUnchanged) {
  std::mt19937 rng(11);
  const LobeEnvironment lobes = randomLobes(4);
  const ShCoefficientsRGB env = lobes.coefficients(15);
  for (const KernelShape& shape : kShapes) {
    const ZonalWeights w = decompose(shape, 15);
    const Rotation r = randomRotation(rng), q = randomRotation(rng);
    const Rotation qr = makeRotation(q.apply(r.major), q.apply(r.minor), q.apply(r.centre));
    const auto before = isdIntegral(w, directionsFor(15, kDefaultUsage), env, r);
    const auto after = isdIntegral(w, directionsFor(15, kDefaultUsage), lobes.coefficients(15, &q), qr);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(before[c], after[c], 1e-12 * meanRadiance(env, c));
  }
}

// sigma -> 0: the kernel tends to a delta and the integral to E_L(centre). A Gaussian of width
// sigma scales band l by ~1 - l(l+1) sigma^2/2, so |I - E_L(r)| <= sum_l l(l+1) sigma^2/2 |E_l(r)|,
// which at L = 15, sigma = 1e-3 is below 1e-4 of the mean here; the delta kernel itself is exact.
TEST(Isd, SigmaToZeroGivesThePointValue) {
  const ShCoefficientsRGB env = randomLobes(5).coefficients(15);
  std::mt19937 rng(12);
  const Rotation rotation = randomRotation(rng);
  const auto point = evaluateExpansion(env, rotation.centre);
  const ZonalSolver solver(directionsFor(15, kDefaultUsage), 15, kDefaultUsage);
  const auto delta = isdIntegral(solver.solve(deltaKernelCoefficients(15)), solver.directions(), env, rotation);
  const auto narrow = isdIntegral(decompose({1e-3, 1e-3}, 15), solver.directions(), env, rotation);
  const auto wider = isdIntegral(decompose({1e-2, 1e-2}, 15), solver.directions(), env, rotation);
  for (int c = 0; c < 3; ++c) {
    const double mean = meanRadiance(env, c);
    EXPECT_NEAR(delta[c], point[c], 1e-12 * mean);
    EXPECT_NEAR(narrow[c], point[c], 1e-4 * mean);
    // and the approach is quadratic in sigma: 10x sigma gives ~100x the deviation.
    EXPECT_GT(std::abs(wider[c] - point[c]), 30.0 * std::abs(narrow[c] - point[c]));
  }
}

// Rotations with det -1, non-orthonormal columns or NaN are rejected with a message.
TEST(Isd, FrameValidationRejectsNonRotations) {
  auto message = [](auto&& attempt) {
    try {
      attempt();
    } catch (const isd::Error& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message([] { makeRotation({1, 0, 0}, {0, 1, 0}, {0, 0, -1}); }).find("determinant"), std::string::npos);
  EXPECT_NE(message([] { makeRotation({1, 0, 0}, {0.01, 1, 0}, {0, 0, 1}); }).find("orthonormal"), std::string::npos);
  EXPECT_NE(message([] { makeRotation({std::nan(""), 0, 0}, {0, 1, 0}, {0, 0, 1}); }).find("NaN"), std::string::npos);
  EXPECT_THROW(rotationFromCentreAndMajor({0, 0, 1}, {0, 0, 2}), isd::Error);
  EXPECT_NO_THROW(makeRotation({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}));
}

}  // namespace
}  // namespace isd::sh
