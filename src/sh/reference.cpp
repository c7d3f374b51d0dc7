#include "sh/reference.h"

#include <cmath>
#include <numbers>

#include "sh/quadrature.h"
#include "sh/sh_eval.h"

namespace isd::sh {
namespace {

template <typename Real>
std::array<double, 3> isdSum(const ZonalWeights& weights, const std::vector<Vec3>& directions,
                             const ShCoefficientsRGB& env, const Rotation& rotation) {
  const int lmax = weights.lmax;
  const int bands = std::min(lmax, env.lmax);
  const int stride = weights.directions;
  const ShEvaluator<Real> evaluator(bands);
  std::vector<Real> basis(evaluator.count());
  std::vector<Real> env_real(3 * evaluator.count());
  for (int i = 0; i < evaluator.count(); ++i)
    for (int c = 0; c < 3; ++c) env_real[3 * i + c] = Real(env.rgb[i][c]);
  Real sum[3] = {0, 0, 0};
  for (int m = 0; m < stride; ++m) {
    const Vec3 d = rotation.apply(directions[m]);
    evaluator.evaluate(Real(d.x), Real(d.y), Real(d.z), basis.data());
    for (int l = 0; l <= bands; ++l) {
      const Real w = Real(weights.w[static_cast<size_t>(l) * stride + m]);
      if (w == Real(0)) continue;
      Real band[3] = {0, 0, 0};  // E_l(R d_m)
      for (int k = -l; k <= l; ++k) {
        const int i = shIndex(l, k);
        for (int c = 0; c < 3; ++c) band[c] += env_real[3 * i + c] * basis[i];
      }
      for (int c = 0; c < 3; ++c) sum[c] += w * band[c];
    }
  }
  return {double(sum[0]), double(sum[1]), double(sum[2])};
}

}  // namespace

std::array<double, 3> isdIntegral(const ZonalWeights& weights, const std::vector<Vec3>& directions,
                                  const ShCoefficientsRGB& env, const Rotation& rotation) {
  return isdSum<double>(weights, directions, env, rotation);
}

std::array<double, 3> isdIntegralFloat(const ZonalWeights& weights, const std::vector<Vec3>& directions,
                                       const ShCoefficientsRGB& env, const Rotation& rotation) {
  return isdSum<float>(weights, directions, env, rotation);
}

std::array<double, 3> bruteForceIntegral(const KernelShape& shape, const Rotation& rotation,
                                         const ShCoefficientsRGB& env, int refinement) {
  validateKernelShape(shape);
  const KernelQuadratureSize size = kernelQuadratureSize(shape, env.lmax, refinement);
  const QuadratureRule rule = gaussLegendre(size.theta_nodes, 0.0, kernelSupportAngle(shape));
  const ShEvaluator<double> evaluator(env.lmax);
  std::vector<double> basis(evaluator.count());
  double weighted[3] = {0, 0, 0}, total = 0.0;
  for (size_t i = 0; i < rule.nodes.size(); ++i) {
    const double theta = rule.nodes[i], st = std::sin(theta), ct = std::cos(theta);
    for (int j = 0; j < size.phi_nodes; ++j) {
      const double phi = 2.0 * std::numbers::pi * (j + 0.5) / size.phi_nodes;
      const Vec3 local = {st * std::cos(phi), st * std::sin(phi), ct};
      const double k = kernelUnnormalised(shape, local) * rule.weights[i] * st;
      if (k == 0.0) continue;
      total += k;
      const Vec3 s = rotation.apply(local);
      evaluator.evaluate(s.x, s.y, s.z, basis.data());
      double r = 0.0, g = 0.0, b = 0.0;
      for (int i = 0; i < evaluator.count(); ++i) {
        r += env.rgb[i][0] * basis[i];
        g += env.rgb[i][1] * basis[i];
        b += env.rgb[i][2] * basis[i];
      }
      weighted[0] += k * r;
      weighted[1] += k * g;
      weighted[2] += k * b;
    }
  }
  return {weighted[0] / total, weighted[1] / total, weighted[2] / total};
}

}  // namespace isd::sh
