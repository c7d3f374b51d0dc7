// SH evaluation against independent references: mpmath test vectors (tools/sh_reference), the
// addition theorem against Bonnet's Legendre recurrence, and orthonormality by quadrature.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "sh/quadrature.h"
#include "sh/sh_basis.h"
#include "sh/sh_eval.h"

namespace isd::sh {
namespace {

struct ReferenceValue {
  int l, k;
  double x, y, z, value;
};

std::vector<ReferenceValue> loadReference() {
  std::ifstream file(std::string(ISD_SOURCE_DIR) + "/tests/sh/data/sh_reference_values.txt");
  std::vector<ReferenceValue> values;
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    ReferenceValue v{};
    std::string value_text;
    fields >> v.l >> v.k >> v.x >> v.y >> v.z >> value_text;
    v.value = std::strtod(value_text.c_str(), nullptr);  // values below DBL_MIN read as 0
    values.push_back(v);
  }
  return values;
}

// Worst |ours - reference| / bandMagnitude(l) over reference values with l in [lmin, lmax].
template <typename Real>
double worstRelativeError(const std::vector<ReferenceValue>& reference, int lmin, int lmax) {
  ShEvaluator<Real> evaluator(lmax);
  std::vector<Real> values(evaluator.count());
  double worst = 0.0;
  const ReferenceValue* evaluated_at = nullptr;  // the file is grouped by direction
  for (const ReferenceValue& r : reference) {
    if (r.l < lmin || r.l > lmax) continue;
    if (!evaluated_at || evaluated_at->x != r.x || evaluated_at->y != r.y || evaluated_at->z != r.z) {
      evaluator.evaluate(Real(r.x), Real(r.y), Real(r.z), values.data());
      evaluated_at = &r;
    }
    const double error = std::abs(double(values[shIndex(r.l, r.k)]) - r.value) / bandMagnitude(r.l);
    worst = std::max(worst, error);
  }
  return worst;
}

TEST(ShEval, ReferenceVectorsCoverTheRequiredRange) {
  const std::vector<ReferenceValue> reference = loadReference();
  ASSERT_GT(reference.size(), 5000u) << "tests/sh/data/sh_reference_values.txt missing or short";
  int highest = 0;
  for (const ReferenceValue& r : reference) highest = std::max(highest, r.l);
  EXPECT_EQ(highest, 1000);
}

// Double: 1e-12 relative to the band magnitude up to l = 1000 (issue 3), the requirement itself.
// Near the poles the recurrence's error grows like l^2 eps: 2e-11 at l = 1000 when run in plain
// double (measured), which is why the double path recurs in long double.
TEST(ShEval, DoubleMatchesHighPrecisionReferenceToDegree1000) {
  const std::vector<ReferenceValue> reference = loadReference();
  ASSERT_FALSE(reference.empty());
  EXPECT_LT(worstRelativeError<double>(reference, 0, 1000), 1e-12);
}

// Float: 1e-4 to l = 40 and 1e-3 to l = 150 (issue 3). Includes the rounding of the direction to
// float, ~l * 6e-8 relative, part of what a shader sees.
TEST(ShEval, FloatMatchesHighPrecisionReference) {
  const std::vector<ReferenceValue> reference = loadReference();
  ASSERT_FALSE(reference.empty());
  EXPECT_LT(worstRelativeError<float>(reference, 0, 40), 1e-4);
  EXPECT_LT(worstRelativeError<float>(reference, 41, 150), 1e-3);
}

// The project's phase convention pinned by closed forms: no Condon-Shortley phase.
TEST(ShEval, LowOrderClosedFormsFixTheConvention) {
  const double x = 0.48, y = -0.6, z = 0.64;  // unit
  const std::vector<double> v = evaluateSh(2, x, y, z);
  const double c1 = std::sqrt(3.0 / (4.0 * std::numbers::pi));
  EXPECT_NEAR(v[shIndex(1, -1)], c1 * y, 1e-15);
  EXPECT_NEAR(v[shIndex(1, 0)], c1 * z, 1e-15);
  EXPECT_NEAR(v[shIndex(1, 1)], c1 * x, 1e-15);
  const double c2 = std::sqrt(15.0 / (4.0 * std::numbers::pi));
  EXPECT_NEAR(v[shIndex(2, -2)], c2 * x * y, 1e-15);
  EXPECT_NEAR(v[shIndex(2, 1)], c2 * x * z, 1e-15);
  EXPECT_NEAR(v[shIndex(2, 2)], 0.5 * c2 * (x * x - y * y), 1e-15);
}

// Legendre polynomial P_l by Bonnet's recurrence: independent of the associated recurrence.
double legendreP(int l, double t) {
  double p0 = 1.0, p1 = t;
  if (l == 0) return 1.0;
  for (int k = 2; k <= l; ++k) {
    const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

std::vector<double> randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  double x = normal(rng), y = normal(rng), z = normal(rng);
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

// Addition theorem sum_k y_l^k(a) y_l^k(b) = (2l+1)/(4 pi) P_l(a.b): a random pair, a pair with a
// pole, and a == b. Tolerance 1e-12 of (2l+1)/(4 pi): Bonnet's recurrence in double carries
// ~l^2 eps = 1.6e-12 itself at l = 120 near t = 1, so 1e-12 at l <= 80 where it is 7e-13.
TEST(ShEval, AdditionTheorem) {
  constexpr int kLmax = 80;
  std::mt19937_64 rng(3);
  ShEvaluator<double> evaluator(kLmax);
  std::vector<double> ya(evaluator.count()), yb(evaluator.count());
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<double> a = randomUnit(rng), b = randomUnit(rng);
    if (trial == 0) a = {0.0, 0.0, 1.0};
    if (trial == 1) b = a;
    evaluator.evaluate(a[0], a[1], a[2], ya.data());
    evaluator.evaluate(b[0], b[1], b[2], yb.data());
    const double cosine = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    for (int l = 0; l <= kLmax; ++l) {
      double sum = 0.0;
      for (int k = -l; k <= l; ++k) sum += ya[shIndex(l, k)] * yb[shIndex(l, k)];
      const double scale = (2.0 * l + 1.0) / (4.0 * std::numbers::pi);
      ASSERT_NEAR(sum, scale * legendreP(l, cosine), 1e-12 * scale) << "l=" << l << " trial " << trial;
    }
  }
}

// Underflow near sin t = 1/e: with the sectoral seed lost, bands would come out short. The
// addition theorem at a == b (sum_k y_l^k^2 = (2l+1)/(4 pi)) sees any lost order. Double at
// l = 1946 around the first failure point of a naive recurrence (m = 747, z = 0.93,
// background.md 3.2); float at l = 400 (naive float breaks from l ~ 237).
TEST(ShEval, NoBandLostToSectoralUnderflow) {
  const double z = 0.93, s = std::sqrt(1.0 - z * z);
  {
    constexpr int kL = 1946;
    ShEvaluator<double> evaluator(kL);
    std::vector<double> v(evaluator.count());
    evaluator.evaluate(s * 0.6, s * 0.8, z, v.data());
    double sum = 0.0;
    for (int k = -kL; k <= kL; ++k) sum += v[shIndex(kL, k)] * v[shIndex(kL, k)];
    EXPECT_NEAR(sum / ((2.0 * kL + 1.0) / (4.0 * std::numbers::pi)), 1.0, 1e-9);
  }
  {
    constexpr int kL = 400;
    ShEvaluator<float> evaluator(kL);
    std::vector<float> v(evaluator.count());
    evaluator.evaluate(float(s * 0.6), float(s * 0.8), float(z), v.data());
    double sum = 0.0;
    for (int k = -kL; k <= kL; ++k) sum += double(v[shIndex(kL, k)]) * v[shIndex(kL, k)];
    // float rounding over 400 recurrence steps: a few 1e-3 at most; a lost order costs > 1e-2.
    EXPECT_NEAR(sum / ((2.0 * kL + 1.0) / (4.0 * std::numbers::pi)), 1.0, 1e-2);
  }
}

// Never a NaN or Inf at any degree, float or double, including the poles and near-poles.
TEST(ShEval, AlwaysFiniteToMaximumDegree) {
  const double zs[] = {1.0, -1.0, 1.0 - 1e-13, 0.93, 0.5, 0.0, -0.93, -1.0 + 1e-7};
  ShEvaluator<float> float_evaluator(kMaxDegree);
  ShEvaluator<double> double_evaluator(kMaxDegree);
  std::vector<float> vf(float_evaluator.count());
  std::vector<double> vd(double_evaluator.count());
  for (double z : zs) {
    const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
    float_evaluator.evaluate(float(s * 0.28), float(s * 0.96), float(z), vf.data());
    double_evaluator.evaluate(s * 0.28, s * 0.96, z, vd.data());
    for (size_t i = 0; i < vf.size(); ++i) {
      ASSERT_TRUE(std::isfinite(vf[i])) << "float index " << i << " z=" << z;
      ASSERT_TRUE(std::isfinite(vd[i])) << "double index " << i << " z=" << z;
    }
  }
}

// Orthonormality: Gauss-Legendre in cos t (exact for degree 2L) times the trapezoid rule in phi
// with 2L+2 nodes (exact for orders up to 2L+1); the Gram matrix must be I to rounding (1e-13).
TEST(ShEval, OrthonormalByQuadrature) {
  constexpr int kLmax = 16;
  const QuadratureRule rule = gaussLegendre(kLmax + 1);
  const int phi_count = 2 * kLmax + 2;
  ShEvaluator<double> evaluator(kLmax);
  const int n = evaluator.count();
  std::vector<double> gram(n * n, 0.0), y(n);
  for (size_t i = 0; i < rule.nodes.size(); ++i)
    for (int j = 0; j < phi_count; ++j) {
      const double z = rule.nodes[i], s = std::sqrt(1.0 - z * z);
      const double phi = 2.0 * std::numbers::pi * (j + 0.37) / phi_count;
      evaluator.evaluate(s * std::cos(phi), s * std::sin(phi), z, y.data());
      const double w = rule.weights[i] * 2.0 * std::numbers::pi / phi_count;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) gram[a * n + b] += w * y[a] * y[b];
    }
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) ASSERT_NEAR(gram[a * n + b], a == b ? 1.0 : 0.0, 1e-13) << a << "," << b;
}

TEST(ShEval, BatchEqualsSingleEvaluation) {
  constexpr int kLmax = 30;
  const std::vector<float> xyz = {0.f, 0.f, 1.f, 0.6f, 0.f, 0.8f, -0.36f, 0.48f, -0.8f};
  ShEvaluator<float> evaluator(kLmax);
  std::vector<float> batch(3 * evaluator.count()), single(evaluator.count());
  evaluator.evaluateBatch(xyz.data(), 3, batch.data());
  for (int d = 0; d < 3; ++d) {
    evaluator.evaluate(xyz[3 * d], xyz[3 * d + 1], xyz[3 * d + 2], single.data());
    for (int i = 0; i < evaluator.count(); ++i) ASSERT_EQ(batch[d * evaluator.count() + i], single[i]);
  }
}

}  // namespace
}  // namespace isd::sh
