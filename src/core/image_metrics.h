// Image error metrics used by the tests and the benchmark: RMSE in linear HDR and PSNR after the
// fixed display transform (core/tonemap.h), over all pixels or over a mask. Mean FLIP is computed
// by NVIDIA's flip-evaluator package in the benchmark script (bench/), not here.
#pragma once

#include <cstddef>

#include "core/image.h"

namespace isd {

struct ImageError {
  double rmse_linear = 0;       // sqrt(mean over pixels and channels of (a - b)^2)
  double psnr_tonemapped = 0;   // 10 log10(1 / MSE) of the tonemapped [0, 1] values
  size_t pixels = 0;            // pixels compared
};

// `mask` (may be null) selects pixels whose first channel is > 0.5. Throws isd::Error(kUsage)
// when sizes differ.
ImageError compareImages(const ImageRGB& reference, const ImageRGB& image, const ImageRGB* mask, float exposure);

}  // namespace isd
