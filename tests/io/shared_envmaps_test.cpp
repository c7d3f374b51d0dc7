// The real envmaps in ../shared/assets/envmaps load with the sizes, clamp counts and brightness
// that SOURCES.md states (numbers measured there with independent decoders). Load times are
// printed for the README.
#include <chrono>
#include <cstdio>

#include <gtest/gtest.h>

#include "io/envmap_io.h"

namespace {

struct SharedEnvmap {
  const char* file;
  int width;
  int height;
  size_t clamped_texels;
  double peak_luminance;  // SOURCES.md, Rec.709 luminance of the brightest pixel
  double mean_luminance;
};

// SOURCES.md "Environment maps" table; blender_forest.exr's 784 texels with small negative
// components come from DWAB ringing and must be clamped.
constexpr SharedEnvmap kSharedEnvmaps[] = {
    {"venice_sunset_1k.hdr", 1024, 512, 0, 2091, 0.425},
    {"studio_small_03_1k.hdr", 1024, 512, 0, 3352, 1.85},
    {"st_fagans_interior_1k.hdr", 1024, 512, 0, 1111, 0.730},
    {"blender_forest.exr", 1024, 512, 784, 954, 0.545},
    {"debevec_pisa_256x128.hdr", 256, 128, 0, 3.87, 0.159},
};

class SharedEnvmapTest : public ::testing::TestWithParam<SharedEnvmap> {};

TEST_P(SharedEnvmapTest, LoadsWithStatedSizeClampCountAndBrightness) {
  const SharedEnvmap& expected = GetParam();
  const std::filesystem::path path =
      std::filesystem::path(ISD_SHARED_ASSETS_DIR) / "envmaps" / expected.file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared asset not present: " << path;

  isd::io::EnvLoadReport report;
  const auto start = std::chrono::steady_clock::now();
  const isd::ImageRGB image = isd::io::loadEnvmap(path, &report);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ timing ] %s: %dx%d loaded in %.1f ms\n", expected.file, image.width, image.height,
              seconds * 1e3);

  EXPECT_EQ(image.width, expected.width);
  EXPECT_EQ(image.height, expected.height);
  EXPECT_EQ(report.clamped_texels, expected.clamped_texels);
  EXPECT_TRUE(report.warnings.empty());

  double peak = 0.0, sum = 0.0;
  for (size_t i = 0; i < image.texels.size(); i += 3) {
    const double luminance = 0.2126 * image.texels[i] + 0.7152 * image.texels[i + 1] +
                             0.0722 * image.texels[i + 2];
    peak = std::max(peak, luminance);
    sum += luminance;
  }
  const double mean = sum / (static_cast<double>(image.width) * image.height);
  // RGBE stores 8 mantissa bits; decoders differ by up to half a step (bin centre or not), i.e.
  // < 0.4 % per texel. SOURCES.md rounds to 3-4 digits. 1 % covers both, and still catches a
  // wrong exponent bias (a factor of 2) or a wrong channel order.
  EXPECT_NEAR(peak, expected.peak_luminance, 0.01 * expected.peak_luminance);
  EXPECT_NEAR(mean, expected.mean_luminance, 0.01 * expected.mean_luminance);
}

INSTANTIATE_TEST_SUITE_P(All, SharedEnvmapTest, ::testing::ValuesIn(kSharedEnvmaps),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
