// `isd metrics`: error of an image against a reference (RMSE linear, PSNR tonemapped), over all
// pixels and over an optional mask, as one JSON object on stdout (read by bench/ scripts).
#include <cstdio>

#include "app/args.h"
#include "app/commands.h"
#include "core/error.h"
#include "core/image_metrics.h"
#include "io/image_write.h"

namespace isd::app {

int runMetrics(const Words& words) {
  Args args(words, {"reference", "image", "mask", "exposure"}, {"help"});
  if (args.has("help") || !args.get("reference") || !args.get("image")) {
    std::fputs("usage: isd metrics --reference R.exr --image I.exr [--mask M.exr] [--exposure E]\n",
               args.has("help") ? stdout : stderr);
    return args.has("help") ? 0 : static_cast<int>(ExitCode::kUsage);
  }
  const float exposure = static_cast<float>(args.getDouble("exposure", 1.0));
  ImageRGB reference = io::readExr(*args.get("reference"));
  ImageRGB image = io::readExr(*args.get("image"));
  ImageError all = compareImages(reference, image, nullptr, exposure);
  std::printf("{\"rmse_linear\": %.9g, \"psnr_tonemapped\": %.6g, \"pixels\": %zu", all.rmse_linear,
              all.psnr_tonemapped, all.pixels);
  if (auto mask_path = args.get("mask")) {
    ImageRGB mask = io::readExr(*mask_path);
    ImageError masked = compareImages(reference, image, &mask, exposure);
    std::printf(", \"rmse_linear_mask\": %.9g, \"psnr_tonemapped_mask\": %.6g, \"mask_pixels\": %zu",
                masked.rmse_linear, masked.psnr_tonemapped, masked.pixels);
  }
  std::printf("}\n");
  return 0;
}

}  // namespace isd::app
