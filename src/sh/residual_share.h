// How much of an envmap the full-frequency hybrid's residual E - E_L still carries once a wide
// footprint has filtered it (issue 7: "choose L so that the residual's share of energy is small
// where footprints are wide"). The footprint is taken as an isotropic Gaussian of width sigma, the
// kernel of sh/kernel.h with sigma_major = sigma_minor; by Funk-Hecke it scales band l by g_l, so
//   share(L, sigma) = sum_l g_l^2 |R_l|^2 / sum_l g_l^2 |E_l|^2,
//   |R_l|^2 = (1 - h_l)^2 |E_l|^2 for l <= L (h_l the window), |E_l|^2 above L,
// with |E_l|^2 = sum_k (e_l^k)^2 the band energies of the unwindowed envmap (docs/method.md,
// "Full frequency", "Which L").
#pragma once

#include <vector>

#include "sh/sh_coefficients.h"
#include "sh/window.h"

namespace isd::sh {

// g_l for l = 0..lmax of the isotropic Gaussian exp(-t^2 / (2 sigma^2)) (t the angle to its
// centre, on [0, min(pi, kSupportSigmas sigma)]): 2 pi int K P_l(cos t) sin t dt over the same
// integral with P_0, by Gauss-Legendre in t with the kernel's theta node count doubled until two
// sizes agree to 1e-12. g_0 = 1. Throws isd::Error(kUsage) for sigma not in (0, pi] or lmax < 0.
std::vector<double> isotropicGaussianAttenuation(double sigma, int lmax);

// |E_l|^2 of the Rec. 709 luminance of linear RGB coefficients, l = 0..lmax (the coefficients'
// window is not undone: pass unwindowed ones).
std::vector<double> luminanceBandEnergy(const ShCoefficientsRGB& coefficients);

// share(L, sigma) above, for the bands band_energy holds (its size must exceed L + 1: the bands
// above L are the residual's own); attenuation from isotropicGaussianAttenuation, at least as
// long as band_energy. Throws isd::Error(kUsage) on sizes that do not fit or an energy that is
// not positive.
double residualShare(const std::vector<double>& band_energy, int lmax, Window window,
                     const std::vector<double>& attenuation);

}  // namespace isd::sh
