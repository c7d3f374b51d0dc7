// The cube-map baseline: its face mapping against Vulkan's selection rule, and a flat mirror, where
// the reflection derivatives vanish except for the perspective change, so textureGrad must pick
// (close to) mip 0 and return the baked E_L at r. A wrong face orientation, a swapped face or
// wrong cube derivatives (LOD too high) fail these checks.
#include <gtest/gtest.h>

#include <cmath>

#include "image/render_fixture.h"
#include "render/camera_setup.h"
#include "render/cubemap_pass.h"
#include "render/envmap_sampling.h"
#include "render/renderer.h"

namespace isd::test {
namespace {

// Vulkan's face selection and (s, t) projection (spec "Cube Map Face Selection and Transformations").
void projectToFace(glm::vec3 d, int* face, float* s, float* t) {
  glm::vec3 a = glm::abs(d);
  float sc, tc, ma;
  if (a.x >= a.y && a.x >= a.z) {
    *face = d.x > 0 ? 0 : 1, ma = a.x, sc = d.x > 0 ? -d.z : d.z, tc = -d.y;
  } else if (a.y >= a.z) {
    *face = d.y > 0 ? 2 : 3, ma = a.y, sc = d.x, tc = d.y > 0 ? d.z : -d.z;
  } else {
    *face = d.z > 0 ? 4 : 5, ma = a.z, sc = d.z > 0 ? d.x : -d.x, tc = -d.y;
  }
  *s = 0.5f * (sc / ma + 1.0f), *t = 0.5f * (tc / ma + 1.0f);
}

TEST(Cubemap, TexelDirectionsInvertVulkansFaceSelection) {
  const int size = 8;
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        int got_face;
        float s, t;
        projectToFace(render::cubeTexelDirection(face, i, j, size), &got_face, &s, &t);
        ASSERT_EQ(got_face, face);
        EXPECT_NEAR(s, (i + 0.5f) / size, 1e-5f);
        EXPECT_NEAR(t, (j + 0.5f) / size, 1e-5f);
      }
}

TEST(Cubemap, FlatMirrorReturnsTheBakedEnvironmentAtR) {
  constexpr int kSize = 128;
  const glm::vec3 corners[4] = {{-2, -1, -1}, {2, -1, -1}, {2, -1, -6}, {-2, -1, -6}};
  scene::Scene floor = makeQuadScene(corners, glm::vec3(0, 1, 0), glm::vec3(1.0f));
  // A smooth environment (low-order variation), so mip 0 bilinear is close to the function itself.
  auto radiance = [](glm::vec3 d) { return glm::vec3(1.0f + 0.5f * d.x, 1.0f + 0.5f * d.y, 1.0f + 0.5f * d.z); };
  render::RenderSettings settings;
  settings.width = kSize;
  settings.height = kSize;
  settings.cubemap = render::bakeCube(64, radiance);
  ImageRGB envmap(64, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      glm::vec3 d(0, 1, 0);
      for (int c = 0; c < 3; ++c) envmap.at(x, y)[c] = radiance(d)[c];
    }
  render::Renderer renderer(sharedContext(), floor, envmap, settings);
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f);
  camera.target = glm::vec3(0.0f, -0.5f, -3.0f);
  camera.yfov_degrees = 50.0f;
  render::CameraFrame frame = render::makeCameraFrame(camera, kSize, kSize, 0.01f);
  render::FrameRequest request{render::Method::kCubemap, 1, 0};
  ImageRGB image = renderer.render(frame, request);
  int checked = 0;
  double worst = 0.0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      glm::vec3 d = render::cameraRay(frame, x + 0.5f, y + 0.5f, kSize, kSize);
      if (d.y >= -0.05f) continue;
      glm::vec3 p = d * (-1.0f / d.y);
      if (p.x < -1.8f || p.x > 1.8f || p.z > -1.2f || p.z < -5.8f) continue;  // away from the quad's edge
      glm::vec3 expected = radiance(glm::reflect(d, glm::vec3(0, 1, 0)));
      for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(image.at(x, y)[c] - expected[c])));
      ++checked;
    }
  ASSERT_GT(checked, 3000);
  // The function changes by at most 0.5 per radian; a cube texel at 64^2 spans ~0.03 rad and
  // textureGrad's footprint on a flat mirror is under a texel, so the error is a few thousandths.
  EXPECT_LT(worst, 0.01) << "cube lookup off by " << worst;
}

}  // namespace
}  // namespace isd::test
