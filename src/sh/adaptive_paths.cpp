#include "sh/adaptive_paths.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace isd::sh {
namespace {

// Wave directions sampled in [0, pi/2] (every response here is even in both axes).
constexpr int kThetaSamples = 33;

double gaussianResponse(double k, double s1, double s2, double cos_t, double sin_t) {
  return std::exp(-0.5 * k * k * (cos_t * cos_t * s1 * s1 + sin_t * sin_t * s2 * s2));
}

template <typename BandError>
double weightedError(const std::vector<double>& beta, BandError band_error) {
  double total = 0.0;
  for (size_t l = 1; l < beta.size(); ++l)
    if (beta[l] != 0.0) total += beta[l] * band_error(std::sqrt(double(l) * (l + 1.0)), static_cast<int>(l));
  return total;
}

}  // namespace

std::vector<double> bandWeights(const ShCoefficientsRGB& env) {
  const double luma[3] = {0.2126, 0.7152, 0.0722};
  std::vector<double> beta(env.lmax + 1, 0.0);
  auto luminance = [&](int index) {
    return luma[0] * env.rgb[index][0] + luma[1] * env.rgb[index][1] + luma[2] * env.rgb[index][2];
  };
  const double dc = std::abs(luminance(0));
  if (!(dc > 0.0)) return beta;
  for (int l = 0; l <= env.lmax; ++l) {
    double energy = 0.0;
    for (int k = -l; k <= l; ++k) energy += luminance(l * (l + 1) + k) * luminance(l * (l + 1) + k);
    beta[l] = std::sqrt(energy) / dc;
  }
  return beta;
}

double deltaPathError(double s1, double s2, const std::vector<double>& beta) {
  (void)s2;  // the worst wave direction is along the major axis
  return weightedError(beta, [&](double k, int) { return 1.0 - gaussianResponse(k, s1, s2, 1.0, 0.0); });
}

double cubaturePathError(double s1, double s2, const std::vector<double>& beta) {
  const double step = std::sqrt(3.0);
  return weightedError(beta, [&](double k, int) {
    double worst = 0.0;
    for (int t = 0; t < kThetaSamples; ++t) {
      const double theta = 0.5 * M_PI * t / (kThetaSamples - 1);
      const double c = std::cos(theta), s = std::sin(theta);
      const double rule = (1.0 + std::cos(step * k * c * s1) + std::cos(step * k * s * s2)) / 3.0;
      worst = std::max(worst, std::abs(rule - gaussianResponse(k, s1, s2, c, s)));
    }
    return worst;
  });
}

double truncationError(double s1, double s2, int degree, const std::vector<double>& beta) {
  // The weakest attenuation of band l is across the minor axis.
  return weightedError(beta, [&](double k, int l) { return l > degree ? gaussianResponse(k, s1, s2, 0.0, 1.0) : 0.0; });
}

std::vector<int> isdBucketDegrees(int lmax) {
  std::vector<int> degrees;
  for (int d : {2, 4, 7, 11, 15, 22, 30})
    if (d < lmax) degrees.push_back(d);
  degrees.push_back(lmax);
  return degrees;
}

double AdaptivePathTable::logSigmaMin() const { return std::log(params.sigma_min); }
double AdaptivePathTable::logSigmaStep() const {
  return (std::log(params.sigma_max) - std::log(params.sigma_min)) / params.sigma_count;
}

uint32_t AdaptivePathTable::lookup(double sigma_major, double sigma_minor) const {
  const double position = (std::log(std::max(sigma_major, 1e-30)) - logSigmaMin()) / logSigmaStep();
  const int i = std::clamp(static_cast<int>(std::floor(position)), 0, params.sigma_count - 1);
  const double aspect = sigma_major > 0.0 ? sigma_minor / sigma_major : 0.0;
  const int j = std::clamp(static_cast<int>(std::floor(aspect * params.aspect_count)), 0, params.aspect_count - 1);
  return path[static_cast<size_t>(j) * params.sigma_count + i];
}

AdaptivePathTable buildAdaptivePathTable(const ShCoefficientsRGB& env, const AdaptivePathParams& params) {
  if (!(params.tolerance >= 0.0) || !std::isfinite(params.tolerance))
    throw Error(ExitCode::kUsage, "--tolerance must be a finite number >= 0");
  if (params.sigma_count < 1 || params.aspect_count < 1 || !(params.sigma_min > 0.0) ||
      !(params.sigma_max > params.sigma_min))
    throw Error(ExitCode::kInternal, "adaptive path grid is empty or unordered");
  AdaptivePathTable table;
  table.params = params;
  table.lmax = env.lmax;
  table.bucket_degrees = isdBucketDegrees(env.lmax);
  const std::vector<double> beta = bandWeights(env);
  const double log_min = table.logSigmaMin(), log_step = table.logSigmaStep();
  table.path.resize(static_cast<size_t>(params.sigma_count) * params.aspect_count);
  for (int j = 0; j < params.aspect_count; ++j) {
    const double aspect_low = double(j) / params.aspect_count, aspect_high = double(j + 1) / params.aspect_count;
    for (int i = 0; i < params.sigma_count; ++i) {
      // The first cell also holds everything narrower (its low edge is 0), the last everything wider.
      const double s_low = i == 0 ? 0.0 : std::exp(log_min + i * log_step);
      const double s_high = i + 1 == params.sigma_count ? 1e30 : std::exp(log_min + (i + 1) * log_step);
      uint32_t path = kPathIsdBase + static_cast<uint32_t>(table.bucket_degrees.size() - 1);
      if (deltaPathError(s_high, s_high * aspect_high, beta) <= params.tolerance) {
        path = kPathDelta;
      } else if (params.cubature && cubaturePathError(s_high, s_high * aspect_high, beta) <= params.tolerance) {
        path = kPathCubature;
      } else {
        for (size_t b = 0; b + 1 < table.bucket_degrees.size(); ++b)
          if (truncationError(s_low, s_low * aspect_low, table.bucket_degrees[b], beta) <= params.tolerance) {
            path = kPathIsdBase + static_cast<uint32_t>(b);
            break;
          }
      }
      table.path[static_cast<size_t>(j) * params.sigma_count + i] = path;
    }
  }
  return table;
}

double pathCost(uint32_t path, const AdaptivePathTable& table) {
  const double full = (table.lmax + 1.0) * (table.lmax + 1.0);
  if (path == kPathDelta) return full;
  if (path == kPathCubature) return 5.0 * full;
  const int d = table.bucket_degrees.at(path - kPathIsdBase);
  return double(directionCount(d, table.params.usage)) * (d + 1.0) * (d + 1.0);
}

}  // namespace isd::sh
