// FXAA 3.11 on a hard, slanted edge: a white mirror quad over a dark constant sky, so the only
// contrast in the image is the quad's aliased silhouette. FXAA must leave pixels away from the
// edge untouched (its contrast test), change edge pixels only towards values between the two sides,
// and bring the edge closer to the 16x16 supersampled reference in display space (where it works).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/image_metrics.h"
#include "core/tonemap.h"
#include "image/render_fixture.h"
#include "render/camera_setup.h"
#include "render/renderer.h"

namespace isd::test {
namespace {

constexpr int kSize = 96;

TEST(Fxaa, SmoothsASlantedEdgeTowardsTheReferenceAndNothingElse) {
  // A quad facing the camera, rotated ~20 degrees in the image plane so its edges are staircases.
  const float c = std::cos(0.35f), s = std::sin(0.35f);
  auto corner = [&](float x, float y) { return glm::vec3(c * x - s * y, s * x + c * y, -3.0f); };
  const glm::vec3 corners[4] = {corner(-0.6f, -0.6f), corner(0.6f, -0.6f), corner(0.6f, 0.6f), corner(-0.6f, 0.6f)};
  scene::Scene quad = makeQuadScene(corners, glm::vec3(0, 0, 1), glm::vec3(1.0f));
  ImageRGB envmap(64, 32);
  // The camera looks down -Z (the map's centre, u = 0.5) and the quad, facing +Z, reflects towards
  // +Z (u = 0 or 1): dark around the centre of the map, bright elsewhere.
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      float u = (x + 0.5f) / 64.0f;
      for (int ch = 0; ch < 3; ++ch) envmap.at(x, y)[ch] = (u > 0.25f && u < 0.75f) ? 0.05f : 3.0f;
    }
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f);
  camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
  camera.yfov_degrees = 40.0f;
  render::RenderSettings settings;
  settings.width = kSize;
  settings.height = kSize;
  settings.fxaa = true;
  render::Renderer renderer(sharedContext(), quad, envmap, settings);
  render::CameraFrame frame = render::makeCameraFrame(camera, kSize, kSize, 0.01f);

  render::FrameRequest plain{render::Method::kNone, 1, 0}, fxaa{render::Method::kNone, 1, 12};
  render::FrameRequest reference{render::Method::kSsaa, 16, 0};
  ImageRGB before = renderer.render(frame, plain);
  ImageRGB after = renderer.render(frame, fxaa);
  ImageRGB truth = renderer.render(frame, reference);

  const float dark = tonemapChannel(0.05f, 1.0f), bright = tonemapChannel(3.0f, 1.0f);
  int changed = 0, edge_pixels = 0;
  ImageRGB edge_mask(kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      bool near_edge = false;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          int nx = std::clamp(x + dx, 0, kSize - 1), ny = std::clamp(y + dy, 0, kSize - 1);
          near_edge = near_edge || std::abs(before.at(nx, ny)[0] - before.at(x, y)[0]) > 0.5f;
        }
      float display_before = tonemapChannel(before.at(x, y)[0], 1.0f);
      float display_after = tonemapChannel(after.at(x, y)[0], 1.0f);
      if (!near_edge) {
        ASSERT_NEAR(display_after, display_before, 1e-5f) << "FXAA changed a flat pixel at " << x << "," << y;
        continue;
      }
      ++edge_pixels;
      edge_mask.at(x, y)[0] = 1.0f;
      changed += std::abs(display_after - display_before) > 1e-3f;
      EXPECT_GE(display_after, dark - 1e-4f);
      EXPECT_LE(display_after, bright + 1e-4f);
    }
  ASSERT_GT(edge_pixels, 100);
  EXPECT_GT(changed, edge_pixels / 5) << "FXAA should blend a good share of the staircase";
  ImageError error_before = compareImages(truth, before, &edge_mask, 1.0f);
  ImageError error_after = compareImages(truth, after, &edge_mask, 1.0f);
  std::printf("edge PSNR against SSAA 16x16: no AA %.2f dB, FXAA %.2f dB\n", error_before.psnr_tonemapped,
              error_after.psnr_tonemapped);
  EXPECT_GT(error_after.psnr_tonemapped, error_before.psnr_tonemapped + 1.0);
}

}  // namespace
}  // namespace isd::test
