// Real orthonormal spherical harmonics y_l^k of the project (docs/conventions.md
// "Spherical harmonics"):
//   omega = (sin t cos p, sin t sin p, cos t) in the SH frame (polar axis = world +Y),
//   y_l^0  = Pbar_l^0(cos t),
//   y_l^k  = sqrt2 Pbar_l^k(cos t) cos(k p)    for k > 0,
//   y_l^-k = sqrt2 Pbar_l^k(cos t) sin(k p)    for k > 0,
// with Pbar_l^m = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!) P_l^m and NO Condon-Shortley phase:
// (y_1^-1, y_1^0, y_1^1) = sqrt(3/(4 pi)) (y, z, x). Flat index l(l+1) + k, (L+1)^2 values.
#pragma once

#include <cmath>
#include <numbers>

namespace isd::sh {

constexpr int shIndex(int l, int k) { return l * (l + 1) + k; }
constexpr int shCount(int lmax) { return (lmax + 1) * (lmax + 1); }
// Index of Pbar_l^m (m >= 0) in the triangular Legendre arrays.
constexpr int legendreIndex(int l, int m) { return l * (l + 1) / 2 + m; }
constexpr int legendreCount(int lmax) { return (lmax + 1) * (lmax + 2) / 2; }

// sqrt((2l+1)/(4 pi)): |y_l^0| at the pole, the scale errors are measured against.
inline double bandMagnitude(int l) { return std::sqrt((2.0 * l + 1.0) / (4.0 * std::numbers::pi)); }
// pi_l = sqrt(4 pi/(2l+1)) of the addition theorem y_l^0(w.s) = pi_l sum_k y_l^k(w) y_l^k(s).
inline double zonalFactor(int l) { return std::sqrt(4.0 * std::numbers::pi / (2.0 * l + 1.0)); }

// Largest degree the library accepts anywhere (the evaluator itself has no limit).
constexpr int kMaxDegree = 2000;

}  // namespace isd::sh
