// The band-limited environment every SH method shares (background §5, "same coefficients"):
// the envmap's SH to degree L with the chosen window, and its equirect image E_L, which the
// shading pass samples for `--env-mode sh` (none, SSAA) while ISD integrates the coefficients.
#pragma once

#include "core/image.h"
#include "sh/sh_coefficients.h"
#include "sh/window.h"

namespace isd::render {

struct BandLimitedEnv {
  sh::ShCoefficientsRGB coefficients;  // windowed
  ImageRGB image;                      // E_L at texel centres
  double project_ms = 0;
  double reconstruct_ms = 0;
};

// The E_L image is 8(L+1) x 4(L+1) texels, at least 512 x 256: E_L has no detail finer than
// about pi/L, so bilinear lookups of it differ from evaluating the series by far less than the
// filtering differences being compared (measured in docs/results.md).
BandLimitedEnv makeBandLimitedEnv(const ImageRGB& envmap, int lmax, sh::Window window);

}  // namespace isd::render
