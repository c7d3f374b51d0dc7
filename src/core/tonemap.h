// The fixed display transform used for every PNG, for FXAA's input and for tonemapped metrics:
//   c_display = srgbEncode(1 - exp(-exposure * c_linear)), per channel.
// An exponential shoulder keeps highlights (a sun at 1000x the sky) from clipping hard, and has no
// parameter besides exposure, so every method is compared through the same curve.
#pragma once

#include <cstdint>
#include <vector>

#include "core/image.h"

namespace isd {

float srgbEncode(float linear01);
float tonemapChannel(float linear, float exposure);
// 8-bit sRGB RGB bytes, row 0 at the top (for PNG output).
std::vector<uint8_t> tonemapToSrgb8(const ImageRGB& image, float exposure);

}  // namespace isd
