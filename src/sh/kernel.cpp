#include "sh/kernel.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "sh/quadrature.h"
#include "sh/sh_basis.h"
#include "sh/sh_eval.h"

namespace isd::sh {
namespace {

constexpr double kPi = std::numbers::pi;

// exp(-(t^2) (cos^2 p/(2 s1^2) + sin^2 p/(2 s2^2))): the kernel from (t, cos p, sin p).
double gaussianAt(double theta, double cos_phi, double sin_phi, double inv_two_s1_sq, double inv_two_s2_sq) {
  return std::exp(-theta * theta * (cos_phi * cos_phi * inv_two_s1_sq + sin_phi * sin_phi * inv_two_s2_sq));
}

// Unnormalised integrals of K_u y_l^k at one quadrature size.
std::vector<double> rawCoefficients(const KernelShape& shape, int lmax, KernelQuadratureSize size, bool full) {
  const double theta_max = kernelSupportAngle(shape);
  const QuadratureRule rule = gaussLegendre(size.theta_nodes, 0.0, theta_max);
  const int n_phi = size.phi_nodes;
  const double phi_offset = full ? 0.37 : 0.5;  // 0.5: nodes symmetric under p -> -p, pi - p
  const double inv1 = 1.0 / (2.0 * shape.sigma_major * shape.sigma_major);
  const double inv2 = 1.0 / (2.0 * shape.sigma_minor * shape.sigma_minor);
  std::vector<double> cos_phi(n_phi), sin_phi(n_phi);
  for (int j = 0; j < n_phi; ++j) {
    const double phi = 2.0 * kPi * (j + phi_offset) / n_phi;
    cos_phi[j] = std::cos(phi);
    sin_phi[j] = std::sin(phi);
  }
  // Orders computed: every k (full), or the even k >= 0 only.
  std::vector<int> orders;
  for (int m = 0; m <= lmax; ++m)
    if (full || m % 2 == 0) orders.push_back(m);
  std::vector<double> cos_table(orders.size() * n_phi), sin_table(full ? orders.size() * n_phi : 0);
  for (size_t o = 0; o < orders.size(); ++o)
    for (int j = 0; j < n_phi; ++j) {
      const double phi = 2.0 * kPi * (j + phi_offset) / n_phi;
      cos_table[o * n_phi + j] = std::cos(orders[o] * phi);
      if (full) sin_table[o * n_phi + j] = std::sin(orders[o] * phi);
    }

  const ShEvaluator<double> evaluator(lmax);
  std::vector<double> legendre(legendreCount(lmax)), ring(n_phi);
  std::vector<double> fourier_cos(lmax + 1), fourier_sin(lmax + 1);
  std::vector<double> raw(shCount(lmax), 0.0);
  for (size_t i = 0; i < rule.nodes.size(); ++i) {
    const double theta = rule.nodes[i];
    for (int j = 0; j < n_phi; ++j) ring[j] = gaussianAt(theta, cos_phi[j], sin_phi[j], inv1, inv2);
    for (size_t o = 0; o < orders.size(); ++o) {
      double sum_cos = 0.0, sum_sin = 0.0;
      const double* c = &cos_table[o * n_phi];
      for (int j = 0; j < n_phi; ++j) sum_cos += ring[j] * c[j];
      if (full) {
        const double* s = &sin_table[o * n_phi];
        for (int j = 0; j < n_phi; ++j) sum_sin += ring[j] * s[j];
      }
      fourier_cos[orders[o]] = sum_cos * (2.0 * kPi / n_phi);
      fourier_sin[orders[o]] = sum_sin * (2.0 * kPi / n_phi);
    }
    evaluator.legendre(std::cos(theta), std::sin(theta), legendre.data());
    const double weight = rule.weights[i] * std::sin(theta);  // d omega = sin t dt dp
    for (int l = 0; l <= lmax; ++l)
      for (int m : orders) {
        if (m > l) break;
        const double scale = weight * legendre[legendreIndex(l, m)] * (m == 0 ? 1.0 : std::numbers::sqrt2);
        raw[shIndex(l, m)] += scale * fourier_cos[m];
        if (m > 0 && full) raw[shIndex(l, -m)] += scale * fourier_sin[m];
      }
  }
  return raw;
}

}  // namespace

void validateKernelShape(const KernelShape& shape) {
  if (!std::isfinite(shape.sigma_major) || !std::isfinite(shape.sigma_minor))
    throw isd::Error(isd::ExitCode::kUsage, "kernel width is not finite (NaN or Inf)");
  if (!(shape.sigma_major > 0.0) || !(shape.sigma_minor > 0.0))
    throw isd::Error(isd::ExitCode::kUsage, "kernel widths must be positive (got " +
                                                std::to_string(shape.sigma_major) + ", " +
                                                std::to_string(shape.sigma_minor) + ")");
  if (shape.sigma_minor > shape.sigma_major)
    throw isd::Error(isd::ExitCode::kUsage, "kernel sigma_minor exceeds sigma_major");
}

double kernelUnnormalised(const KernelShape& shape, Vec3 local) {
  const double rho = std::hypot(local.x, local.y);
  const double theta = std::atan2(rho, local.z);
  const double cos_phi = rho > 0.0 ? local.x / rho : 1.0, sin_phi = rho > 0.0 ? local.y / rho : 0.0;
  return gaussianAt(theta, cos_phi, sin_phi, 1.0 / (2.0 * shape.sigma_major * shape.sigma_major),
                    1.0 / (2.0 * shape.sigma_minor * shape.sigma_minor));
}

double kernelSupportAngle(const KernelShape& shape) { return std::min(kPi, kSupportSigmas * shape.sigma_major); }

KernelQuadratureSize kernelQuadratureSize(const KernelShape& shape, int lmax, int refinement) {
  const double theta_max = kernelSupportAngle(shape);
  const double theta_nodes = 32.0 + 4.0 * theta_max / shape.sigma_minor + lmax * theta_max / kPi;
  const double phi_nodes = 2.0 * lmax + 34.0 + 48.0 * shape.sigma_major / shape.sigma_minor;
  return {static_cast<int>(std::ceil(theta_nodes)) * refinement, 2 * static_cast<int>(std::ceil(phi_nodes / 2.0)) * refinement};
}

KernelCoefficients kernelShCoefficients(const KernelShape& shape, int lmax, double tolerance, bool full) {
  validateKernelShape(shape);
  KernelCoefficients result;
  result.shape = shape;
  result.lmax = lmax;
  // Start at half the rule-of-thumb size (bg 4.1), which already agrees with the full size to
  // ~1e-12 in practice; the doubling loop returns the finer of the last two sizes compared.
  const KernelQuadratureSize heuristic = kernelQuadratureSize(shape, lmax);
  KernelQuadratureSize size{std::max(8, heuristic.theta_nodes / 2), std::max(8, 2 * (heuristic.phi_nodes / 4))};
  std::vector<double> coarse = rawCoefficients(shape, lmax, size, full);
  for (int doubling = 0; doubling < 4; ++doubling) {
    const KernelQuadratureSize finer{2 * size.theta_nodes, 2 * size.phi_nodes};
    std::vector<double> fine = rawCoefficients(shape, lmax, finer, full);
    // Normalise both by their own Z before comparing: the table sees normalised values.
    const double z_coarse = coarse[0] * std::sqrt(4.0 * kPi), z_fine = fine[0] * std::sqrt(4.0 * kPi);
    double difference = 0.0;
    for (size_t i = 0; i < fine.size(); ++i)
      difference = std::max(difference, std::abs(fine[i] / z_fine - coarse[i] / z_coarse));
    size = finer;
    coarse = std::move(fine);
    result.convergence = difference;
    if (difference <= tolerance) break;
  }
  if (!(result.convergence <= tolerance))
    throw isd::Error(isd::ExitCode::kInternal, "kernel SH coefficients did not converge (sigma " +
                                                   std::to_string(shape.sigma_major) + ", " +
                                                   std::to_string(shape.sigma_minor) + ")");
  result.normalisation = coarse[0] * std::sqrt(4.0 * kPi);
  result.values.resize(coarse.size());
  for (size_t i = 0; i < coarse.size(); ++i) result.values[i] = coarse[i] / result.normalisation;
  result.size = size;
  if (full)
    for (int l = 0; l <= lmax; ++l)
      for (int k = -l; k <= l; ++k)
        if (k < 0 || k % 2 != 0) result.odd_residual = std::max(result.odd_residual, std::abs(result.values[shIndex(l, k)]));
  return result;
}

}  // namespace isd::sh
