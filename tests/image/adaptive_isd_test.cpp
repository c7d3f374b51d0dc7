// Adaptive ISD against plain ISD on the default scene (src/sh/adaptive_paths.h): the paths it
// takes change the image by no more than its tolerance says, a smaller tolerance changes it
// less, every mirror pixel is on exactly one path, and a scene without mirrors builds no
// curvature or ISD pipeline at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "content/default_envmap.h"
#include "content/default_scene.h"
#include "image/render_fixture.h"
#include "render/adaptive_isd.h"
#include "render/band_limited_env.h"
#include "render/camera_setup.h"
#include "render/isd_table.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace isd::test {
namespace {

constexpr int kWidth = 320, kHeight = 240;

struct Difference {
  double rms = 0, max = 0;
  size_t pixels = 0;
};

// Over mirror pixels (kernel axis non-zero), the largest channel difference per pixel.
Difference mirrorDifference(const ImageRGB& a, const ImageRGB& b, const ImageRGB& axis) {
  Difference d;
  double sum = 0;
  for (size_t i = 0; i < a.texels.size() / 3; ++i) {
    if (axis.texels[3 * i] == 0 && axis.texels[3 * i + 1] == 0 && axis.texels[3 * i + 2] == 0) continue;
    double worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(a.texels[3 * i + c] - b.texels[3 * i + c])));
    sum += worst * worst;
    d.max = std::max(d.max, worst);
    ++d.pixels;
  }
  d.rms = std::sqrt(sum / std::max<size_t>(d.pixels, 1));
  return d;
}

class AdaptiveIsd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    glb_ = content::makeDefaultSceneGlb();
    env_ = render::makeBandLimitedEnv(content::makeDefaultEnvmap(512), 15, sh::kDefaultWindow);
  }
  static scene::Scene scene() { return scene::loadGltfFromMemory(glb_, ".", "default scene"); }

  // One ISD frame of the default scene: plain when tolerance < 0, else adaptive.
  static ImageRGB render(double tolerance, render::FrameTimings* timings, ImageRGB* axis = nullptr,
                         render::IsdVariant variant = render::IsdVariant::kGenerated) {
    scene::Scene s = scene();
    render::RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.isd = render::makeIsdSetup(15, env_.coefficients, variant, sh::kDefaultUsage, nullptr);
    if (tolerance >= 0) {
      sh::AdaptivePathParams params;
      params.tolerance = tolerance;
      render::addAdaptiveIsd(settings, params, nullptr);
    }
    render::Renderer renderer(sharedContext(), s, env_.image, settings);
    render::CameraFrame frame = render::makeCameraFrame(s.cameras.at(0), kWidth, kHeight, 0.01f);
    ImageRGB image = renderer.render(frame, {render::Method::kIsd, 1}, timings);
    if (axis) *axis = renderer.readKernelImages().kernel_centre;
    return image;
  }

  // The tolerance is relative to the envmap's mean radiance, e_0 Y_0 (luminance).
  static double meanRadiance() {
    const auto& e = env_.coefficients.rgb[0];
    return (0.2126 * e[0] + 0.7152 * e[1] + 0.0722 * e[2]) / std::sqrt(4.0 * M_PI);
  }

  static inline std::vector<uint8_t> glb_;
  static inline render::BandLimitedEnv env_;
};

// The error model estimates the RMS change (tests/sh/adaptive_paths_test.cpp checks it against the
// exact integral): the RMS over mirror pixels must stay within tolerance x mean radiance (base
// colours are <= 1), the worst pixel within 3x that (the estimate sums per-band worst cases, so
// it acts as a bound in practice; measured: worst 0.5x here, 1.1x at 640x480), and a 5x smaller tolerance must
// change the image less.
TEST_F(AdaptiveIsd, MatchesPlainIsdWithinItsTolerance) {
  render::FrameTimings plain_timings, loose_timings, strict_timings;
  ImageRGB axis;
  const ImageRGB plain = render(-1.0, &plain_timings, &axis);
  const ImageRGB loose = render(0.01, &loose_timings);
  const ImageRGB strict = render(0.002, &strict_timings);
  const Difference loose_diff = mirrorDifference(plain, loose, axis);
  const Difference strict_diff = mirrorDifference(plain, strict, axis);
  const double scale = meanRadiance();
  std::printf("mirror pixels %zu; |adaptive - plain| at tolerance 0.01: RMS %.2e, max %.2e; at 0.002: RMS %.2e, "
              "max %.2e (mean radiance %.3f)\n",
              loose_diff.pixels, loose_diff.rms, loose_diff.max, strict_diff.rms, strict_diff.max, scale);
  ASSERT_GT(loose_diff.pixels, 20000u);
  EXPECT_LE(loose_diff.rms, 0.01 * scale);
  EXPECT_LE(loose_diff.max, 3 * 0.01 * scale);
  EXPECT_LE(strict_diff.max, 3 * 0.002 * scale);
  EXPECT_LT(strict_diff.rms, loose_diff.rms);

  // Every listed mirror pixel took exactly one path, and the list is the mirror pixels.
  uint32_t on_paths = 0;
  for (uint32_t n : loose_timings.path_pixels) on_paths += n;
  EXPECT_EQ(on_paths, loose_timings.mirror_pixels);
  EXPECT_EQ(loose_timings.mirror_pixels, loose_diff.pixels);
  EXPECT_EQ(plain_timings.mirror_pixels, loose_diff.pixels);
  // The cheap paths carry most pixels on this scene (the point of the exercise).
  EXPECT_GT(loose_timings.path_pixels[sh::kPathDelta] + loose_timings.path_pixels[sh::kPathCubature],
            loose_timings.mirror_pixels / 2);
}

// The generated shader sums the cubature's five points in the swapped order (their kernel in SH,
// then one dot product with the envmap: src/render/isd_shader_source.cpp); the generic one
// evaluates E_L at each point with loops over buffers. Same paths, same pixels: the images may
// differ by float rounding only (the bounds of tests/image/isd_accuracy_test.cpp, relative to the
// pixel's brightest channel).
TEST_F(AdaptiveIsd, GeneratedPathsMatchTheGenericShader) {
  render::FrameTimings generated_timings, generic_timings;
  ImageRGB axis;
  const ImageRGB generated = render(0.01, &generated_timings, &axis);
  const ImageRGB generic = render(0.01, &generic_timings, nullptr, render::IsdVariant::kGeneric);
  ASSERT_EQ(generated_timings.path_pixels, generic_timings.path_pixels);
  ASSERT_GT(generated_timings.path_pixels[sh::kPathCubature], 10000u);
  std::vector<double> errors;
  for (size_t i = 0; i < axis.texels.size() / 3; ++i) {
    if (axis.texels[3 * i] == 0 && axis.texels[3 * i + 1] == 0 && axis.texels[3 * i + 2] == 0) continue;
    double scale = 1e-6, error = 0;
    for (int c = 0; c < 3; ++c) {
      scale = std::max(scale, double(std::abs(generic.texels[3 * i + c])));
      error = std::max(error, double(std::abs(generated.texels[3 * i + c] - generic.texels[3 * i + c])));
    }
    errors.push_back(error / scale);
  }
  ASSERT_GT(errors.size(), 20000u);
  std::sort(errors.begin(), errors.end());
  std::printf("generated against generic, adaptive: %zu mirror pixels, relative difference median %.2e, worst %.2e\n",
              errors.size(), errors[errors.size() / 2], errors.back());
  EXPECT_LT(errors.back(), 5e-4);
  EXPECT_LT(errors[errors.size() / 2], 1e-5);
}

TEST_F(AdaptiveIsd, SceneWithoutMirrorsBuildsNoFilterPipelines) {
  scene::Scene s = scene();
  for (scene::Material& m : s.materials) m.metallic = 0.0f;
  render::RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.mirror_mode = shared::kMirrorMetallic;
  settings.isd = render::makeIsdSetup(15, env_.coefficients, render::IsdVariant::kGenerated, sh::kDefaultUsage, nullptr);
  render::addAdaptiveIsd(settings, {}, nullptr);
  render::Renderer renderer(sharedContext(), s, env_.image, settings);
  EXPECT_FALSE(renderer.hasMirrors());
  EXPECT_FALSE(renderer.hasCurvaturePass());
  EXPECT_EQ(renderer.isdPipelineCount(), 0);
  render::CameraFrame frame = render::makeCameraFrame(s.cameras.at(0), 64, 48, 0.01f);
  const ImageRGB isd = renderer.render(frame, {render::Method::kIsd, 1});
  const ImageRGB none = renderer.render(frame, {render::Method::kNone, 1});
  EXPECT_EQ(isd.texels, none.texels);
}

}  // namespace
}  // namespace isd::test
