#include "sh/residual_share.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "sh/kernel.h"
#include "sh/quadrature.h"

namespace isd::sh {
namespace {

// 2 pi int_0^T exp(-t^2 / (2 sigma^2)) P_l(cos t) sin t dt for l = 0..lmax on an n-node rule;
// P_l by its three-term recurrence (stable for |x| <= 1).
std::vector<double> zonalMoments(double sigma, int lmax, int nodes) {
  const double support = std::min(std::numbers::pi, kSupportSigmas * sigma);
  const QuadratureRule rule = gaussLegendre(nodes, 0.0, support);
  std::vector<double> moments(lmax + 1, 0.0);
  for (size_t i = 0; i < rule.nodes.size(); ++i) {
    const double t = rule.nodes[i], x = std::cos(t);
    const double weight = rule.weights[i] * std::exp(-t * t / (2.0 * sigma * sigma)) * std::sin(t);
    double previous = 0.0, legendre = 1.0;  // P_{l-1}, P_l
    for (int l = 0; l <= lmax; ++l) {
      moments[l] += weight * legendre;
      const double next = ((2.0 * l + 1.0) * x * legendre - l * previous) / (l + 1.0);
      previous = legendre;
      legendre = next;
    }
  }
  for (double& m : moments) m *= 2.0 * std::numbers::pi;
  return moments;
}

}  // namespace

std::vector<double> isotropicGaussianAttenuation(double sigma, int lmax) {
  if (!(sigma > 0.0 && sigma <= std::numbers::pi) || lmax < 0)
    throw Error(ExitCode::kUsage, "isotropic Gaussian attenuation needs sigma in (0, pi] and lmax >= 0");
  // The kernel's own theta node count for this width and degree (kernelQuadratureSize), then
  // doubled until the attenuation stops moving.
  const KernelQuadratureSize start = kernelQuadratureSize({sigma, sigma}, lmax);
  std::vector<double> previous;
  for (int nodes = start.theta_nodes, attempt = 0; attempt < 5; nodes *= 2, ++attempt) {
    std::vector<double> g = zonalMoments(sigma, lmax, nodes);
    const double total = g[0];
    for (double& value : g) value /= total;
    if (!previous.empty()) {
      double change = 0.0;
      for (int l = 0; l <= lmax; ++l) change = std::max(change, std::abs(g[l] - previous[l]));
      if (change <= 1e-12) return g;
    }
    previous = std::move(g);
  }
  throw Error(ExitCode::kInternal, "isotropic Gaussian attenuation did not converge (sigma " +
                                       std::to_string(sigma) + ", lmax " + std::to_string(lmax) + ")");
}

std::vector<double> luminanceBandEnergy(const ShCoefficientsRGB& coefficients) {
  std::vector<double> energy(coefficients.lmax + 1, 0.0);
  for (int l = 0; l <= coefficients.lmax; ++l)
    for (int k = -l; k <= l; ++k) {
      const auto& c = coefficients.rgb[shIndex(l, k)];
      const double luminance = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
      energy[l] += luminance * luminance;
    }
  return energy;
}

double residualShare(const std::vector<double>& band_energy, int lmax, Window window,
                     const std::vector<double>& attenuation) {
  if (lmax < 0 || band_energy.size() <= static_cast<size_t>(lmax + 1) || attenuation.size() < band_energy.size())
    throw Error(ExitCode::kUsage, "residual share: the spectrum must reach beyond L = " + std::to_string(lmax) +
                                      " and the attenuation as far as the spectrum");
  double residual = 0.0, total = 0.0;
  for (size_t l = 0; l < band_energy.size(); ++l) {
    const double seen = attenuation[l] * attenuation[l] * band_energy[l];
    const double kept = static_cast<int>(l) <= lmax ? windowFactor(window, static_cast<int>(l), lmax) : 0.0;
    residual += (1.0 - kept) * (1.0 - kept) * seen;
    total += seen;
  }
  if (!(total > 0.0)) throw Error(ExitCode::kUsage, "residual share: the envmap has no energy");
  return residual / total;
}

}  // namespace isd::sh
