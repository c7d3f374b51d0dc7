// Adaptive ISD (docs/method.md "Adaptive ISD"): which evaluation each pixel's kernel needs, so
// that the full ISD sum is spent only where the footprint asks for it. Per kernel shape
// (sigma_major, sigma_minor) the cheapest path whose estimated error is within a tolerance:
//   delta     E_L(r): one evaluation;
//   cubature  a 5-point Gaussian cubature in the kernel's tangent plane: the centre (weight 1/3)
//             and r rotated by +-sqrt(3) sigma along each axis (weight 1/6 each); exact for every
//             polynomial of degree <= 3 and for a^4, b^4 (it misses only a^2 b^2, which vanishes
//             as the kernel thins): five evaluations;
//   ISD, degree l_b  the ISD sum with bands above l_b dropped (their kernel response is below the
//             tolerance) on the direction set of degree l_b: (2 l_b + 1) evaluations to degree l_b.
//
// Error model. Locally a band-l function is a sum of plane waves of wavenumber k_l =
// sqrt(l(l+1)) (it solves Delta f = -l(l+1) f), so a path's error on band l is the worst, over
// wave directions theta, of |path response - Gaussian response|, with the Gaussian response
// exp(-k^2 (cos^2 theta s1^2 + sin^2 theta s2^2) / 2) (background 4.1: band attenuation). Band l
// of the envmap has RMS ||e_l|| / sqrt(4 pi) over the sphere, so
//   estimated error / mean radiance = sum_l err_l beta_l,   beta_l = ||e_l|| / |e_0|
// (luminance, window included). A path is taken when that is <= tolerance. It is an estimate of
// the typical (RMS) error, not a bound; tests and the benchmark measure the real one.
#pragma once

#include <cstdint>
#include <vector>

#include "sh/directions.h"
#include "sh/sh_coefficients.h"

namespace isd::sh {

// Path codes as the GPU reads them: kPathIsdBase + b is ISD at bucket_degrees[b].
constexpr uint32_t kPathDelta = 0;
constexpr uint32_t kPathCubature = 1;
constexpr uint32_t kPathIsdBase = 2;

// beta_l = ||e_l|| / |e_0| of the luminance coefficients, l = 0..lmax (beta_0 = 1). A black
// envmap (e_0 = 0) gives all zeros: every path is exact on it.
std::vector<double> bandWeights(const ShCoefficientsRGB& env);

// Estimated error / mean radiance of each path for a kernel of widths s1 >= s2 (radians).
double deltaPathError(double s1, double s2, const std::vector<double>& beta);
double cubaturePathError(double s1, double s2, const std::vector<double>& beta);
double truncationError(double s1, double s2, int degree, const std::vector<double>& beta);

// The ladder of ISD degrees for L: those of {2, 4, 7, 11, 15, 22, 30} below L, then L.
std::vector<int> isdBucketDegrees(int lmax);

struct AdaptivePathParams {
  double tolerance = 0.01;
  bool cubature = true;  // false: only delta and the ISD ladder (the two skips)
  int sigma_count = 48;  // log-spaced sigma_major cells over [sigma_min, sigma_max)
  double sigma_min = 1e-4, sigma_max = 2.0;
  int aspect_count = 16;  // aspect = sigma_minor / sigma_major in [j, j+1) / aspect_count
  DirectionUsage usage = kDefaultUsage;  // the ISD paths' decomposition (their direction count)
};

// path[j * sigma_count + i] for sigma_major in cell i, aspect in cell j. Each cell takes the
// cheapest path that is within tolerance over the whole cell (errors evaluated at the cell's
// worst corner: delta and cubature errors grow with both widths, truncation error shrinks), so
// the table never chooses a path that is worse than its tolerance inside the cell.
struct AdaptivePathTable {
  AdaptivePathParams params;
  int lmax = 0;
  std::vector<int> bucket_degrees;
  std::vector<uint32_t> path;
  double logSigmaMin() const;
  double logSigmaStep() const;
  uint32_t lookup(double sigma_major, double sigma_minor) const;  // the GPU's rule, for tests
};

AdaptivePathTable buildAdaptivePathTable(const ShCoefficientsRGB& env, const AdaptivePathParams& params);

// Relative cost of each path in basis-function evaluations: delta (L+1)^2, cubature 5 (L+1)^2,
// ISD at degree d: D(d) (d+1)^2 with D(d) the direction count of params.usage (2 floor(d/2) + 1
// for the default mirror pairs).
double pathCost(uint32_t path, const AdaptivePathTable& table);

}  // namespace isd::sh
