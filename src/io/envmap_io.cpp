#include "io/envmap_io.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "io/exr_codec.h"
#include "io/file_bytes.h"
#include "io/radiance_codec.h"

namespace isd::io {

void checkEnvmapSize(int64_t width, int64_t height, const std::string& source) {
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (width <= 0 || height <= 0)
    throw Error(ExitCode::kBadEnvmap, "'" + source + "' has an empty size (" + size + ")");
  if (width > kMaxEnvmapSide || height > kMaxEnvmapSide ||
      static_cast<uint64_t>(width) * static_cast<uint64_t>(height) > kMaxEnvmapTexels)
    throw Error(ExitCode::kBadEnvmap,
                "'" + source + "' claims an absurd size (" + size + "); the limit is " +
                    std::to_string(kMaxEnvmapSide) + " per side and " +
                    std::to_string(kMaxEnvmapTexels) + " texels");
}

size_t clampNegativeAndNonFinite(ImageRGB& image) {
  size_t clamped = 0;
  for (size_t i = 0; i + 2 < image.texels.size(); i += 3) {
    bool texel_clamped = false;
    for (size_t c = i; c < i + 3; ++c) {
      // `!(v >= 0)` is true for negatives and NaN; +Inf is caught by isfinite.
      if (!(image.texels[c] >= 0.0f) || !std::isfinite(image.texels[c])) {
        image.texels[c] = 0.0f;
        texel_clamped = true;
      }
    }
    clamped += texel_clamped ? 1 : 0;
  }
  return clamped;
}

ImageRGB loadEnvmap(const std::filesystem::path& path, EnvLoadReport* report) {
  const std::string source = path.string();
  const std::vector<uint8_t> bytes = readFileBytes(path, kMaxEnvmapFileBytes, ExitCode::kBadEnvmap);
  ImageRGB image;
  if (hasExrMagic(bytes)) {
    image = decodeExr(bytes, source);
  } else if (hasRadianceMagic(bytes)) {
    image = decodeRadiance(bytes, source);
  } else {
    throw Error(ExitCode::kBadEnvmap,
                "'" + source + "' is not an environment map: it is neither OpenEXR (magic 76 2f 31 01) "
                "nor Radiance .hdr ('#?RADIANCE'), whatever its extension says");
  }

  EnvLoadReport local_report;
  EnvLoadReport& out = report ? *report : local_report;
  out.clamped_texels = clampNegativeAndNonFinite(image);
  out.warnings.clear();
  if (image.width != 2 * image.height) {
    out.warnings.push_back("'" + source + "' is " + std::to_string(image.width) + " x " +
                           std::to_string(image.height) +
                           ", not 2:1; it is used as a lat-long map anyway and will look stretched");
    std::fprintf(stderr, "isd: warning: %s\n", out.warnings.back().c_str());
  }
  return image;
}

}  // namespace isd::io
