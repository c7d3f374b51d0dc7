// The rotated-zonal decomposition of a kernel (docs/background.md 1.3, docs/math.md): for band l
// with directions d_m, K_l = M_l lambda_l, (M_l)_{k,m} = pi_l y_l^k(d_m), solved per band as
//   square prefix (first 2l+1 directions): lambda_l = M_l^-1 K_l,
//   minimum norm (all 2L+1):               lambda_l = M_l^T (M_l M_l^T)^-1 K_l,
//   mirror pairs (sh/mirror_pairs.h):      the same minimum-norm solve restricted to the kernel's
//                                          even cosine terms, on the pairs' orbits.
// The stored weight is w_{l,m} = pi_l lambda_l^m, so that the ISD integral (Funk-Hecke) is
//   I = integral K(R^-1 s) E(s) ds = sum_l sum_m w_{l,m} E_l(R d_m),  E_l = sum_k e_l^k y_l^k.
// No window is folded in: the window lives in the environment coefficients (ShCoefficientsRGB).
#pragma once

#include <vector>

#include "sh/directions.h"
#include "sh/linear_algebra.h"
#include "sh/vec3.h"

namespace isd::sh {

// Weights of one kernel: (lmax+1) x directions, w[l * directions + m] (directions = 2 lmax + 1,
// or 2 floor(lmax/2) + 1 for mirror pairs). In the square-prefix usage the entries m >= 2l+1 are
// 0, so one layout serves every usage.
struct ZonalWeights {
  int lmax = 0;
  int directions = 0;
  std::vector<double> w;
  double at(int l, int m) const { return w[static_cast<size_t>(l) * directions + m]; }
};

// Precomputes, per band, the solve operator P_l (lambda_l = P_l K_l) for one direction set, so
// that decomposing many kernels (a table) costs one small matrix-vector product per band.
class ZonalSolver {
 public:
  // directions.size() must be >= 2 lmax + 1, or a mirror-pair set of degree lmax for
  // kMirrorPairs. Throws isd::Error(kInternal) if a band matrix is singular (never for the
  // shipped sets; a Fibonacci set does it).
  ZonalSolver(std::vector<Vec3> directions, int lmax, DirectionUsage usage);

  int lmax() const { return lmax_; }
  DirectionUsage usage() const { return usage_; }
  const std::vector<Vec3>& directions() const { return directions_; }

  // `kernel` holds K_l^k at shIndex(l, k) for l <= lmax (more entries are ignored). With mirror
  // pairs the kernel must have the symmetry (odd-order and sine terms within 1e-9 of its K_0^0;
  // every kernel of kernel.h has it): throws isd::Error(kInternal) otherwise, since those terms
  // would be dropped.
  ZonalWeights solve(const std::vector<double>& kernel) const;

 private:
  std::vector<Vec3> directions_;
  int lmax_;
  DirectionUsage usage_;
  // P_l: columns x rows_l, pi_l (and, for mirror pairs, the half per lobe of a pair) folded in,
  // so that w = P_l K_l directly; rows_l are the orders k = -l..l, or k = 0, 2, .. for pairs.
  std::vector<Matrix> operators_;
};

// K_l^k of the delta kernel at +z (the sigma -> 0 limit): y_l^k(e_z), i.e. only k = 0 entries.
std::vector<double> deltaKernelCoefficients(int lmax);

}  // namespace isd::sh
