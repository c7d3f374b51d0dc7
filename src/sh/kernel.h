// The filter kernel: an anisotropic spherical Gaussian in its canonical frame (docs/math.md
// "Kernel", docs/background.md section 4.1). Centre +z, major axis +x. With the azimuthal-
// equidistant tangent coordinates of a direction w = (sin t cos p, sin t sin p, cos t),
//   (a, b) = t (cos p, sin p),      |(a, b)| = t = geodesic distance to the centre,
//   K(w) = exp(-a^2/(2 s1^2) - b^2/(2 s2^2)) / Z,      s1 = sigma_major >= s2 = sigma_minor > 0,
// on the whole sphere (t in [0, pi]; at the antipode K is direction-dependent, a jump of size
// exp(-pi^2/(2 s1^2)) only). Z is the exact sphere integral (-> 2 pi s1 s2 for small sigma), so
// the integral of K is 1 and K_0^0 = 1/sqrt(4 pi).
//
// K is even in a and in b, so its SH coefficients (canonical frame) vanish for every sin term
// (k < 0) and every odd k: only y_l^k with even k >= 0 survive.
#pragma once

#include <vector>

#include "sh/vec3.h"

namespace isd::sh {

struct KernelShape {
  double sigma_major = 0.0;  // radians
  double sigma_minor = 0.0;  // radians, <= sigma_major
  double aspect() const { return sigma_minor / sigma_major; }
};

// Throws isd::Error(kUsage) naming the problem for NaN/Inf, sigma <= 0 or sigma_minor > sigma_major.
void validateKernelShape(const KernelShape& shape);

// exp(-a^2/(2 s1^2) - b^2/(2 s2^2)) at a canonical-frame direction (normalised first).
double kernelUnnormalised(const KernelShape& shape, Vec3 local);

// Beyond 12 sigma_major the kernel is below e^-72 ~ 5e-32 of its peak: the theta support used
// by every quadrature here is [0, min(pi, kSupportSigmas * sigma_major)].
constexpr double kSupportSigmas = 12.0;
double kernelSupportAngle(const KernelShape& shape);

// Quadrature sizes for a kernel integrated against band-L functions (background.md 4.1):
// Gauss-Legendre in theta with 32 + 4 t_max/s2 + L t_max/pi nodes, trapezoid in phi with
// 2L + 34 + 48 s1/s2 nodes; `refinement` multiplies both.
struct KernelQuadratureSize {
  int theta_nodes, phi_nodes;
};
KernelQuadratureSize kernelQuadratureSize(const KernelShape& shape, int lmax, int refinement = 1);

struct KernelCoefficients {
  KernelShape shape;
  int lmax = 0;
  double normalisation = 0.0;       // Z
  std::vector<double> values;       // K_l^k at shIndex(l, k), (lmax+1)^2 entries
  double convergence = 0.0;         // max |K_l^k(n nodes) - K_l^k(2n nodes)| at the returned size
  KernelQuadratureSize size{0, 0};  // the finer of the two compared sizes (the returned values)
  double odd_residual = 0.0;        // max |K_l^k| over the coefficients that must vanish (full mode)
};

// K_l^k in the canonical frame by Gauss-Legendre x trapezoid quadrature, refined by doubling
// until two successive sizes agree to `tolerance` (default 1e-10, absolute; |K_l^k| <= 0.29).
// Throws isd::Error(kInternal) if that fails after 4 doublings.
//  full == false: the symmetric phi grid, only even k >= 0 computed (the rest are exactly 0 by
//                 the symmetry above); what the tables use.
//  full == true:  a phi grid offset by 0.37 of a step (not symmetric), every coefficient
//                 computed, and odd_residual reports how far the must-vanish ones are from 0.
KernelCoefficients kernelShCoefficients(const KernelShape& shape, int lmax, double tolerance = 1e-10,
                                        bool full = false);

}  // namespace isd::sh
