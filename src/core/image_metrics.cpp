#include "core/image_metrics.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/tonemap.h"

namespace isd {

ImageError compareImages(const ImageRGB& reference, const ImageRGB& image, const ImageRGB* mask, float exposure) {
  auto same_size = [&](const ImageRGB& other) {
    return other.width == reference.width && other.height == reference.height;
  };
  if (!same_size(image) || (mask && !same_size(*mask)))
    throw Error(ExitCode::kUsage, "images differ in size: " + std::to_string(reference.width) + "x" +
                                      std::to_string(reference.height) + " vs " + std::to_string(image.width) +
                                      "x" + std::to_string(image.height));
  double sum_linear = 0, sum_tonemapped = 0;
  ImageError error;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      if (mask && mask->at(x, y)[0] <= 0.5f) continue;
      ++error.pixels;
      for (int c = 0; c < 3; ++c) {
        double a = reference.at(x, y)[c], b = image.at(x, y)[c];
        sum_linear += (a - b) * (a - b);
        double ta = tonemapChannel(static_cast<float>(a), exposure), tb = tonemapChannel(static_cast<float>(b), exposure);
        sum_tonemapped += (ta - tb) * (ta - tb);
      }
    }
  if (error.pixels == 0) return error;
  const double count = 3.0 * static_cast<double>(error.pixels);
  error.rmse_linear = std::sqrt(sum_linear / count);
  const double mse = sum_tonemapped / count;
  error.psnr_tonemapped = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  return error;
}

}  // namespace isd
