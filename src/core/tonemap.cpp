#include "core/tonemap.h"

#include <algorithm>
#include <cmath>

namespace isd {

float srgbEncode(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float tonemapChannel(float linear, float exposure) {
  if (!std::isfinite(linear) || linear <= 0.0f) return 0.0f;
  return srgbEncode(1.0f - std::exp(-exposure * linear));
}

std::vector<uint8_t> tonemapToSrgb8(const ImageRGB& image, float exposure) {
  std::vector<uint8_t> bytes(image.texels.size());
  for (size_t i = 0; i < bytes.size(); ++i) {
    float v = tonemapChannel(image.texels[i], exposure);
    bytes[i] = static_cast<uint8_t>(std::lround(v * 255.0f));
  }
  return bytes;
}

}  // namespace isd
