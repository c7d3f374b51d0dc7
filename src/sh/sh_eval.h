// Evaluation of all real SH bands 0..L at a direction, in float or double, by the fully
// normalised associated-Legendre recurrence of docs/background.md section 3.1 (never
// factorials), with the recurrence constants a_lm, b_lm precomputed in double and stored in the
// working precision.
//
// Underflow: the sectoral seed Pbar_m^m ~ sin^m(t) underflows near sin t ~ 1/e long before the
// band it seeds becomes O(1) (float from l ~ 237, double from l ~ 1926, background 3.2). The
// recurrence therefore carries the seed as mantissa * kScale^-exponent and only publishes a value
// once its exponent is back to 0; while it is still scaled the true value is below
// kScale^-1 (1e-12 in float, 1e-90 in double) and is written as 0. So nothing is ever NaN or Inf
// and no band is lost, at any degree.
//
// Working precision: float runs in float (it stands for the shader). double runs the recurrence
// in long double (x87 80-bit on x86-64), because near the poles the three-term recurrence has a
// near-double root and its rounding error grows like l^2 eps: 2e-11 at l = 1000 in plain double,
// above the 1e-12 requirement; with a 64-bit mantissa it is ~1e-14 (measured in
// docs/stability.md). Where long double is plain double the double path loses only that margin.
#pragma once

#include <cstddef>
#include <vector>

#include "sh/sh_basis.h"

namespace isd::sh {

template <typename Real>
struct ShWorkType {
  using type = Real;
};
template <>
struct ShWorkType<double> {
  using type = long double;
};

template <typename Real>
class ShEvaluator {
 public:
  explicit ShEvaluator(int lmax);

  int lmax() const { return lmax_; }
  int count() const { return shCount(lmax_); }

  // out[shIndex(l, k)] = y_l^k(x, y, z) for all l <= lmax at the SH-frame direction (x, y, z),
  // which is normalised first (in the working precision), so it must not be zero.
  void evaluate(Real x, Real y, Real z, Real* out) const;
  // `count` directions packed xyz; out holds count * this->count() values, direction-major.
  void evaluateBatch(const Real* xyz, std::size_t count, Real* out) const;
  // out[legendreIndex(l, m)] = Pbar_l^m(cos t) for 0 <= m <= l <= lmax (includes 1/sqrt(4 pi)).
  void legendre(Real cos_theta, Real sin_theta, Real* out) const;

 private:
  // Runs the order-m column of the recurrence from its (scaled) seed and hands each published
  // Pbar_l^m, l = m..lmax, to `sink(l, value)`.
  using Work = typename ShWorkType<Real>::type;
  template <typename Sink>
  void runColumn(int m, Work seed, int seed_exponent, Work cos_theta, Sink&& sink) const;
  template <typename Sink>
  void runAllColumns(Work cos_theta, Work sin_theta, Sink&& sink) const;

  int lmax_;
  std::vector<Work> a_;           // a_lm at legendreIndex(l, m), l >= m + 2
  std::vector<Work> b_;           // b_lm at legendreIndex(l, m), l >= m + 2
  std::vector<Work> seed_step_;   // sqrt((2m+1)/(2m)), Pbar_m^m = seed_step_[m] sin t Pbar_{m-1}^{m-1}
  std::vector<Work> first_step_;  // sqrt(2m+3), Pbar_{m+1}^m = first_step_[m] cos t Pbar_m^m
};

extern template class ShEvaluator<float>;
extern template class ShEvaluator<double>;

// Convenience for tests and tools: all (lmax+1)^2 values at one direction, in double.
std::vector<double> evaluateSh(int lmax, double x, double y, double z);

}  // namespace isd::sh
