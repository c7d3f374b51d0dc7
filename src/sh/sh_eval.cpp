#include "sh/sh_eval.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"

namespace isd::sh {
namespace {

// Scale factor for the underflow-safe seed: 2^40 in float, 2^300 in double. A seed below
// 1/kScale is multiplied by kScale (exponent + 1); one multiplication by sin t >= kTinySin then
// cannot leave the normal range (float: 2^-40 * 2^-60 > 2^-126; double: 2^-300 * 2^-600).
template <typename Real>
struct ScaleTraits;
template <>
struct ScaleTraits<float> {
  static constexpr int kScaleBits = 40;
  static constexpr int kTinySinBits = 60;
};
template <>
struct ScaleTraits<long double> {
  static constexpr int kScaleBits = 300;
  static constexpr int kTinySinBits = 600;
};

}  // namespace

template <typename Real>
ShEvaluator<Real>::ShEvaluator(int lmax) : lmax_(lmax) {
  if (lmax < 0 || lmax > kMaxDegree)
    throw isd::Error(isd::ExitCode::kUsage, "SH degree " + std::to_string(lmax) + " outside [0, " +
                                                std::to_string(kMaxDegree) + "]");
  a_.assign(legendreCount(lmax), Work(0));
  b_.assign(legendreCount(lmax), Work(0));
  seed_step_.assign(lmax + 1, Work(0));
  first_step_.assign(lmax + 1, Work(0));
  // Constants from exact integers, rounded once (in long double, then to the working type).
  using Exact = long double;
  for (int m = 0; m <= lmax; ++m) {
    if (m > 0) seed_step_[m] = Work(std::sqrt(Exact(2 * m + 1) / Exact(2 * m)));
    first_step_[m] = Work(std::sqrt(Exact(2 * m + 3)));
    for (int l = m + 2; l <= lmax; ++l) {
      const long long ll = l, mm = m;
      a_[legendreIndex(l, m)] = Work(std::sqrt(Exact(4 * ll * ll - 1) / Exact(ll * ll - mm * mm)));
      b_[legendreIndex(l, m)] = Work(std::sqrt(Exact((ll - 1) * (ll - 1) - mm * mm) /
                                               Exact(4 * (ll - 1) * (ll - 1) - 1)));
    }
  }
}

template <typename Real>
template <typename Sink>
void ShEvaluator<Real>::runColumn(int m, Work seed, int seed_exponent, Work cos_theta,
                                  Sink&& sink) const {
  const Work inv_scale = std::ldexp(Work(1), -ScaleTraits<Work>::kScaleBits);
  int exponent = seed_exponent;
  Work previous = 0;    // Pbar_{l-2}^m (scaled)
  Work current = seed;  // Pbar_{l-1}^m (scaled), starts as Pbar_m^m
  sink(m, exponent == 0 ? current : Work(0));
  if (m + 1 > lmax_) return;
  previous = current;
  current = first_step_[m] * cos_theta * current;
  for (int l = m + 1;; ++l) {
    // Publish once back in range; a still-scaled value is below 2^-kScaleBits and reads as 0.
    if (exponent > 0 && std::abs(current) > Work(1)) {
      current *= inv_scale;
      previous *= inv_scale;
      --exponent;
    }
    sink(l, exponent == 0 ? current : Work(0));
    if (l == lmax_) break;
    const int index = legendreIndex(l + 1, m);
    const Work next = a_[index] * (cos_theta * current - b_[index] * previous);
    previous = current;
    current = next;
  }
}

template <typename Real>
template <typename Sink>
void ShEvaluator<Real>::runAllColumns(Work cos_theta, Work sin_theta, Sink&& sink) const {
  const Work scale = std::ldexp(Work(1), ScaleTraits<Work>::kScaleBits);
  const Work rescale_below = std::ldexp(Work(1), -ScaleTraits<Work>::kScaleBits);
  const Work tiny_sin = std::ldexp(Work(1), -ScaleTraits<Work>::kTinySinBits);
  // Pbar_0^0 = 1/sqrt(4 pi) = 0.5/sqrt(pi), pi to long double precision.
  Work seed = Work(0.5L / std::sqrt(3.141592653589793238462643383279502884L));
  int exponent = 0;
  for (int m = 0; m <= lmax_; ++m) {
    if (m > 0) {
      // Within kTinySin of a pole every sectoral term is below tiny_sin^m: exactly 0 for us.
      if (sin_theta < tiny_sin) {
        for (int l = m; l <= lmax_; ++l) sink(l, m, Work(0));
        continue;
      }
      seed *= seed_step_[m] * sin_theta;
      while (seed < rescale_below) {
        seed *= scale;
        ++exponent;
      }
    }
    runColumn(m, seed, exponent, cos_theta, [&](int l, Work value) { sink(l, m, value); });
  }
}

template <typename Real>
void ShEvaluator<Real>::legendre(Real cos_theta, Real sin_theta, Real* out) const {
  runAllColumns(Work(cos_theta), Work(sin_theta),
                [out](int l, int m, Work value) { out[legendreIndex(l, m)] = Real(value); });
}

template <typename Real>
void ShEvaluator<Real>::evaluate(Real x, Real y, Real z, Real* out) const {
  // Normalise in the working precision: near a pole P_l is so steep (dP/dz ~ l^2/2) that the
  // 1e-16 by which a double "unit" vector misses length 1 would cost 5e-11 at l = 1000.
  const Work rho = std::hypot(Work(x), Work(y));
  const Work radius = std::hypot(rho, Work(z));
  const Work sin_theta = rho / radius, cos_theta = Work(z) / radius;
  // cos(m p), sin(m p) by angle addition from cos p = x / rho; any azimuth at the poles.
  const Work cos_phi = rho > Work(0) ? Work(x) / rho : Work(1);
  const Work sin_phi = rho > Work(0) ? Work(y) / rho : Work(0);
  const Work sqrt2 = Work(1.414213562373095048801688724209698079L);
  Work cos_m = 1, sin_m = 0;  // cos(m p), sin(m p) for the current order
  int current_m = 0;
  runAllColumns(cos_theta, sin_theta, [&](int l, int m, Work value) {
    if (m != current_m) {  // columns arrive in increasing m, each starting at l = m
      const Work c = cos_m * cos_phi - sin_m * sin_phi;
      sin_m = sin_m * cos_phi + cos_m * sin_phi;
      cos_m = c;
      current_m = m;
    }
    const int centre = l * (l + 1);
    if (m == 0) {
      out[centre] = Real(value);
    } else {
      out[centre + m] = Real(sqrt2 * value * cos_m);
      out[centre - m] = Real(sqrt2 * value * sin_m);
    }
  });
}

template <typename Real>
void ShEvaluator<Real>::evaluateBatch(const Real* xyz, std::size_t count, Real* out) const {
  const std::size_t stride = static_cast<std::size_t>(this->count());
  for (std::size_t i = 0; i < count; ++i)
    evaluate(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], out + i * stride);
}

template class ShEvaluator<float>;
template class ShEvaluator<double>;

std::vector<double> evaluateSh(int lmax, double x, double y, double z) {
  ShEvaluator<double> evaluator(lmax);
  std::vector<double> values(evaluator.count());
  evaluator.evaluate(x, y, z, values.data());
  return values;
}

}  // namespace isd::sh
