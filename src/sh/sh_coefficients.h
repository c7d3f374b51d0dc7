// The SH expansion of an RGB environment: (lmax+1)^2 coefficients per channel in the index order
// l(l+1)+k of sh_basis.h, plus the window already applied to them (so every consumer, CPU or
// GPU, uses the same band-limited E_L; docs/background.md section 5, "same coefficients").
#pragma once

#include <array>
#include <vector>

#include "sh/sh_basis.h"
#include "sh/vec3.h"
#include "sh/window.h"

namespace isd::sh {

struct ShCoefficientsRGB {
  int lmax = 0;
  Window window = Window::kNone;
  std::vector<std::array<double, 3>> rgb;  // shCount(lmax) entries

  ShCoefficientsRGB() = default;
  ShCoefficientsRGB(int lmax_in, Window window_in)
      : lmax(lmax_in), window(window_in), rgb(shCount(lmax_in), {0.0, 0.0, 0.0}) {}
};

// Returns a copy with band l scaled by windowFactor(window, l, lmax); records the window. Applying
// a window to coefficients that already carry one is refused (isd::Error(kUsage)).
ShCoefficientsRGB applyWindow(const ShCoefficientsRGB& coefficients, Window window);

// E_L(s) = sum_lk e_l^k y_l^k(s) at a unit SH-frame direction, in double.
std::array<double, 3> evaluateExpansion(const ShCoefficientsRGB& coefficients, Vec3 s);

// The first bands up to `degree` (<= lmax): E_L with every band above `degree` dropped.
ShCoefficientsRGB truncateCoefficients(const ShCoefficientsRGB& coefficients, int degree);

// The smallest L in [1, cap] whose dropped energy, total_energy minus band_energy[0..L], is at
// most `tolerance` of total_energy (cap when none is): --lmax auto.
int smallestDegreeWithin(const std::vector<double>& band_energy, double total_energy, double tolerance, int cap);

// Throws isd::Error(kBadEnvmap) naming `what` if the count does not match lmax or a value is
// not finite.
void validateCoefficients(const ShCoefficientsRGB& coefficients, const char* what);

}  // namespace isd::sh
