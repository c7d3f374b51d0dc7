// ISD against the supersampled reference on the default scene (all methods on the same windowed
// E_15): on interior mirror pixels ISD must remove a good part of the error that plain lookups
// (`none`) leave against SSAA 16x16. The bound is below what was measured (docs/results.md: about
// 40% less RMSE at 640x480, and see the printed figures here); it does NOT claim ISD beats SSAA
// 4x4, which it does not on this scene (near-silhouette and high-curvature pixels, where the
// first-order footprint is poor; docs/results.md explains).
#include <gtest/gtest.h>

#include <cmath>

#include "content/default_envmap.h"
#include "content/default_scene.h"
#include "core/image_metrics.h"
#include "image/render_fixture.h"
#include "render/band_limited_env.h"
#include "render/camera_setup.h"
#include "render/isd_table.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace isd::test {
namespace {

constexpr int kWidth = 240, kHeight = 180;

TEST(IsdVsReference, IsdRemovesMuchOfTheLookupErrorOnInteriorMirrorPixels) {
  std::vector<uint8_t> glb = content::makeDefaultSceneGlb();
  scene::Scene scene = scene::loadGltfFromMemory(glb, ".", "default scene");
  render::BandLimitedEnv env = render::makeBandLimitedEnv(content::makeDefaultEnvmap(512), 15, sh::kDefaultWindow);
  render::RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.isd = render::makeIsdSetup(15, env.coefficients, render::IsdVariant::kGenerated, sh::kDefaultUsage, nullptr);
  render::Renderer renderer(sharedContext(), scene, env.image, settings);
  render::CameraFrame frame = render::makeCameraFrame(scene.cameras.at(0), kWidth, kHeight, 0.01f);

  render::FrameRequest none{render::Method::kNone, 1}, isd{render::Method::kIsd, 1};
  render::FrameRequest reference{render::Method::kSsaa, 16}, ssaa2{render::Method::kSsaa, 2};
  ImageRGB none_image = renderer.render(frame, none);
  ImageRGB isd_image = renderer.render(frame, isd);
  ImageRGB mask = renderer.readKernelImages().interior_mirror;
  ImageRGB ssaa2_image = renderer.render(frame, ssaa2);
  ImageRGB reference_image = renderer.render(frame, reference);

  ImageError none_error = compareImages(reference_image, none_image, &mask, 1.0f);
  ImageError isd_error = compareImages(reference_image, isd_image, &mask, 1.0f);
  ImageError ssaa2_error = compareImages(reference_image, ssaa2_image, &mask, 1.0f);
  std::printf("interior mirror RMSE vs SSAA16 (%zu px): none %.5f, ISD %.5f, SSAA 2x2 %.5f\n", isd_error.pixels,
              none_error.rmse_linear, isd_error.rmse_linear, ssaa2_error.rmse_linear);
  ASSERT_GT(isd_error.pixels, 10000u);
  EXPECT_LT(isd_error.rmse_linear, 0.8 * none_error.rmse_linear);
  EXPECT_GT(isd_error.psnr_tonemapped, none_error.psnr_tonemapped);
}

// --footprint 2x: the kernel from four G-buffer samples per pixel must beat the 1x kernel on
// interior mirror pixels of the default scene (same renderer settings otherwise; docs/method.md).
// Measured at 240x180: 0.0301 -> 0.0092 (SSAA 2x2: 0.0162); the bound asks for half.
TEST(IsdVsReference, TwoTimesFootprintBeatsTheOneTimesFootprint) {
  std::vector<uint8_t> glb = content::makeDefaultSceneGlb();
  scene::Scene scene = scene::loadGltfFromMemory(glb, ".", "default scene");
  render::BandLimitedEnv env = render::makeBandLimitedEnv(content::makeDefaultEnvmap(512), 15, sh::kDefaultWindow);
  render::CameraFrame frame = render::makeCameraFrame(scene.cameras.at(0), kWidth, kHeight, 0.01f);
  ImageRGB images[2], mask, reference;
  for (int scale = 1; scale <= 2; ++scale) {
    render::RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.isd = render::makeIsdSetup(15, env.coefficients, render::IsdVariant::kGenerated, sh::kDefaultUsage, nullptr);
    settings.footprint_scale = scale;
    render::Renderer renderer(sharedContext(), scene, env.image, settings);
    images[scale - 1] = renderer.render(frame, {render::Method::kIsd, 1});
    if (scale == 1) {
      mask = renderer.readKernelImages().interior_mirror;
      reference = renderer.render(frame, {render::Method::kSsaa, 16});
    }
  }
  ImageError one = compareImages(reference, images[0], &mask, 1.0f), two = compareImages(reference, images[1], &mask, 1.0f);
  std::printf("interior mirror RMSE vs SSAA16: 1x footprint %.5f, 2x footprint %.5f\n", one.rmse_linear, two.rmse_linear);
  EXPECT_LT(two.rmse_linear, 0.5 * one.rmse_linear);
}

}  // namespace
}  // namespace isd::test
