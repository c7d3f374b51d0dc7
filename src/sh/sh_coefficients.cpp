#include "sh/sh_coefficients.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "sh/sh_eval.h"

namespace isd::sh {

ShCoefficientsRGB applyWindow(const ShCoefficientsRGB& coefficients, Window window) {
  if (coefficients.window != Window::kNone && window != Window::kNone)
    throw isd::Error(isd::ExitCode::kUsage, std::string("coefficients already carry the ") +
                                                windowName(coefficients.window) + " window");
  ShCoefficientsRGB result = coefficients;
  const std::vector<double> factors = windowFactors(window, coefficients.lmax);
  for (int l = 0; l <= coefficients.lmax; ++l)
    for (int k = -l; k <= l; ++k)
      for (double& channel : result.rgb[shIndex(l, k)]) channel *= factors[l];
  if (window != Window::kNone) result.window = window;
  return result;
}

std::array<double, 3> evaluateExpansion(const ShCoefficientsRGB& coefficients, Vec3 s) {
  const std::vector<double> basis = evaluateSh(coefficients.lmax, s.x, s.y, s.z);
  std::array<double, 3> sum = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < basis.size(); ++i)
    for (int c = 0; c < 3; ++c) sum[c] += coefficients.rgb[i][c] * basis[i];
  return sum;
}

void validateCoefficients(const ShCoefficientsRGB& coefficients, const char* what) {
  if (coefficients.lmax < 0 || coefficients.lmax > kMaxDegree)
    throw isd::Error(isd::ExitCode::kBadEnvmap,
                     std::string(what) + ": lmax " + std::to_string(coefficients.lmax) +
                         " outside [0, " + std::to_string(kMaxDegree) + "]");
  if (static_cast<int>(coefficients.rgb.size()) != shCount(coefficients.lmax))
    throw isd::Error(isd::ExitCode::kBadEnvmap,
                     std::string(what) + ": " + std::to_string(coefficients.rgb.size()) +
                         " coefficients, lmax " + std::to_string(coefficients.lmax) + " needs " +
                         std::to_string(shCount(coefficients.lmax)));
  for (std::size_t i = 0; i < coefficients.rgb.size(); ++i)
    for (double value : coefficients.rgb[i])
      if (!std::isfinite(value))
        throw isd::Error(isd::ExitCode::kBadEnvmap, std::string(what) + ": coefficient " +
                                                        std::to_string(i) + " is not finite");
}

ShCoefficientsRGB truncateCoefficients(const ShCoefficientsRGB& coefficients, int degree) {
  if (degree < 0 || degree > coefficients.lmax)
    throw Error(ExitCode::kInternal, "cannot truncate degree " + std::to_string(coefficients.lmax) + " SH to " +
                                         std::to_string(degree));
  ShCoefficientsRGB out(degree, coefficients.window);
  std::copy(coefficients.rgb.begin(), coefficients.rgb.begin() + shCount(degree), out.rgb.begin());
  return out;
}

int smallestDegreeWithin(const std::vector<double>& band_energy, double total_energy, double tolerance, int cap) {
  double kept = 0.0;
  for (int l = 0; l < static_cast<int>(band_energy.size()) && l <= cap; ++l) {
    kept += band_energy[l];
    if (l >= 1 && total_energy - kept <= tolerance * total_energy) return l;
  }
  return cap;
}

}  // namespace isd::sh
