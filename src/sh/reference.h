// CPU reference evaluators of the kernel integral I = integral K(R^-1 s) E_L(s) ds:
//  - isdIntegral: the ISD sum of docs/background.md 1.4 from zonal weights and the environment
//    coefficients, I = sum_l sum_m w_{l,m} sum_k e_l^k y_l^k(R d_m), in double (or in float, the
//    way the GPU pass does it: float directions, float SH recurrence, float weights and sums);
//  - bruteForceIntegral: independent quadrature of K(R^-1 s) E_L(s) over the kernel's own
//    frame, normalised by the same quadrature of K (so it shares no code with the
//    coefficient/decomposition path except the SH evaluation of E_L).
#pragma once

#include <array>
#include <vector>

#include "sh/decomposition.h"
#include "sh/frame.h"
#include "sh/kernel.h"
#include "sh/sh_coefficients.h"

namespace isd::sh {

// `weights.lmax` bands are used (<= env.lmax; missing env bands count as 0).
std::array<double, 3> isdIntegral(const ZonalWeights& weights, const std::vector<Vec3>& directions,
                                  const ShCoefficientsRGB& env, const Rotation& rotation);
std::array<double, 3> isdIntegralFloat(const ZonalWeights& weights, const std::vector<Vec3>& directions,
                                       const ShCoefficientsRGB& env, const Rotation& rotation);

// Gauss-Legendre x trapezoid over the kernel frame with kernelQuadratureSize(shape, env.lmax,
// refinement) nodes. refinement 2 gives ~1e-12 against the converged value for the shapes of
// the tests (checked by doubling in the tests).
std::array<double, 3> bruteForceIntegral(const KernelShape& shape, const Rotation& rotation,
                                         const ShCoefficientsRGB& env, int refinement = 2);

}  // namespace isd::sh
