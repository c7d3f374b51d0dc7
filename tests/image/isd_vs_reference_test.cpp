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

TEST(IsdVsReference, IsdRemovesMuchOfTheLookupErrorOnInteriorMirrorPixels) {
  constexpr int kWidth = 240, kHeight = 180;
  std::vector<uint8_t> glb = content::makeDefaultSceneGlb();
  scene::Scene scene = scene::loadGltfFromMemory(glb, ".", "default scene");
  render::BandLimitedEnv env = render::makeBandLimitedEnv(content::makeDefaultEnvmap(512), 15, sh::kDefaultWindow);
  render::RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.isd = render::makeIsdSetup(15, env.coefficients, render::IsdVariant::kGenerated, nullptr);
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

}  // namespace
}  // namespace isd::test
