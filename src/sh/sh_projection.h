// SH projection of an equirectangular envmap and reconstruction of the band-limited map,
// separable per texel row (docs/background.md section 3.4): per row a Fourier sum in phi, then the
// Legendre sum in theta, O(W H L + H L^2) instead of O(W H L^2).
//
// Texel (column j, row i) of a W x H map has its centre at u = (j+1/2)/W, v = (i+1/2)/H, i.e.
// theta_i = pi v and phi_j = pi - 2 pi u in the SH frame (docs/conventions.md).
#pragma once

#include <vector>

#include "core/image.h"
#include "sh/sh_coefficients.h"

namespace isd::sh {

// How a row is weighted in cos(theta) (the phi sum is always the trapezoid rule 2 pi/W, exact for
// orders below W/2):
//  kFejer: Fejer's first rule on the texel-centre nodes, w_i = (2/H)[1 - 2 sum_{k=1}^{H/2}
//          cos(2k theta_i)/(4k^2-1)]. Exact for band-limited maps with H, W >= 2L+1, so project
//          then reconstruct returns a band-limited map to ~1e-14. The default.
//  kArea:  w_i = cos(theta_i,top) - cos(theta_i,bottom), the texel's exact solid angle (what GPU
//          code usually does); about 1e-5 relative from Fejer on smooth maps.
enum class RowQuadrature { kFejer, kArea };

std::vector<double> rowWeights(int height, RowQuadrature rule);

// Unwindowed coefficients e_l^k = integral of E y_l^k (apply a window afterwards with
// applyWindow). thread_count 0 = one per hardware thread (at most 8). Throws isd::Error(kUsage)
// for an empty image or lmax outside [0, kMaxDegree], kBadEnvmap for non-finite texels.
ShCoefficientsRGB projectEquirect(const ImageRGB& image, int lmax,
                                  RowQuadrature rule = RowQuadrature::kFejer, int thread_count = 0);

// The W x H equirect image of E_L = sum e_l^k y_l^k, sampled at texel centres.
ImageRGB reconstructEquirect(const ShCoefficientsRGB& coefficients, int width, int height,
                             int thread_count = 0);

}  // namespace isd::sh
