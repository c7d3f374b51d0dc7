// Headless image tests of `--method none` against an independent CPU computation: the camera ray
// and reflection computed analytically per pixel centre, the envmap looked up by the CPU bilinear
// oracle. Tolerances: the GPU filters with reduced sub-texel weight precision (8 bits on most
// hardware) and evaluates atan/acos and the interpolated position in float, so each pixel may
// differ by a small fraction of the spread of the four texels it blends, plus float rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "image/render_fixture.h"
#include "render/camera_setup.h"
#include "render/irradiance.h"
#include "render/renderer.h"

namespace isd::test {
namespace {

constexpr int kWidth = 160, kHeight = 120;
constexpr float kTexelRangeFraction = 0.02f;  // sub-texel position error bound, as a fraction of spread
constexpr float kRelativeRounding = 2e-4f;    // float rounding of the lookup and tint

struct FloorSetup {
  scene::Scene scene;
  scene::Camera camera;
  glm::vec3 tint{0.8f, 0.9f, 1.0f};
};

// A mirror floor y = -1, x in [-2, 2], z in [-6, -1], seen from the origin looking down the -Z axis.
FloorSetup makeFloor() {
  FloorSetup setup;
  const glm::vec3 corners[4] = {{-2, -1, -1}, {2, -1, -1}, {2, -1, -6}, {-2, -1, -6}};
  setup.scene = makeQuadScene(corners, glm::vec3(0, 1, 0), setup.tint);
  setup.camera.eye = glm::vec3(0.0f);
  setup.camera.target = glm::vec3(0.0f, -0.5f, -3.0f);
  setup.camera.yfov_degrees = 50.0f;
  return setup;
}

// From either side: the floor's plane lies ahead of the eye along the ray.
bool hitsFloor(const render::CameraFrame& frame, float px, float py) {
  glm::vec3 d = render::cameraRay(frame, px, py, kWidth, kHeight);
  if (d.y == 0.0f) return false;
  float t = (-1.0f - frame.eye.y) / d.y;
  if (!(t > 0.0f)) return false;
  glm::vec3 p = frame.eye + t * d;
  return p.x > -2.0f && p.x < 2.0f && p.z < -1.0f && p.z > -6.0f;
}

enum class PixelClass { kMirror, kBackground, kEdge };

PixelClass classify(const render::CameraFrame& frame, int x, int y) {
  int hits = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) hits += hitsFloor(frame, x + dx + 0.5f, y + dy + 0.5f);
  return hits == 9 ? PixelClass::kMirror : hits == 0 ? PixelClass::kBackground : PixelClass::kEdge;
}

// visit(x, y, ray, on_floor) for every pixel whose 3x3 neighbourhood is all floor or all background.
template <class Visit>
void forEachUnambiguousPixel(const render::CameraFrame& frame, Visit&& visit) {
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const PixelClass kind = classify(frame, x, y);
      if (kind != PixelClass::kEdge)
        visit(x, y, render::cameraRay(frame, x + 0.5f, y + 0.5f, kWidth, kHeight), kind == PixelClass::kMirror);
    }
}

// What the oracle expects where the ray d lands: on the floor, the tinted reflection about its
// `normal`; elsewhere the envmap itself. `range` is the texel spread the tolerance scales with.
glm::vec3 expectedRadiance(const FloorSetup& setup, const ImageRGB& envmap, glm::vec3 d, bool on_floor,
                           glm::vec3 normal, glm::vec3* range) {
  if (!on_floor) return sampleEquirectCpu(envmap, d, range);
  const glm::vec3 value = setup.tint * sampleEquirectCpu(envmap, glm::reflect(d, normal), range);
  *range *= setup.tint;
  return value;
}

bool withinTolerance(float got, float expected, float range) {
  return std::abs(got - expected) <= kRelativeRounding * (1.0f + std::abs(expected)) + kTexelRangeFraction * range;
}

ImageRGB renderNone(const scene::Scene& scene, const ImageRGB& envmap, const scene::Camera& camera,
                    int mirror_mode = shared::kMirrorAll) {
  render::RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.mirror_mode = mirror_mode;
  settings.irradiance_sh = render::diffuseIrradianceSh(envmap);
  render::Renderer renderer(sharedContext(), scene, envmap, settings);
  return renderer.render(render::makeCameraFrame(camera, kWidth, kHeight, 0.01f));
}

TEST(RenderOracle, BackgroundAndFlatMirrorMatchCpuLookup) {
  FloorSetup setup = makeFloor();
  ImageRGB envmap = makeTestEnvmap(256);
  ImageRGB image = renderNone(setup.scene, envmap, setup.camera);
  render::CameraFrame frame = render::makeCameraFrame(setup.camera, kWidth, kHeight, 0.01f);

  int mirror_pixels = 0, background_pixels = 0, failures = 0;
  std::vector<float> errors;
  forEachUnambiguousPixel(frame, [&](int x, int y, glm::vec3 d, bool on_floor) {
    glm::vec3 range;
    const glm::vec3 expected = expectedRadiance(setup, envmap, d, on_floor, glm::vec3(0, 1, 0), &range);
    ++(on_floor ? mirror_pixels : background_pixels);
    const float* got = image.at(x, y);
    for (int c = 0; c < 3; ++c) {
      errors.push_back(std::abs(got[c] - expected[c]) / (1.0f + std::abs(expected[c])));
      if (!withinTolerance(got[c], expected[c], range[c]) && ++failures <= 5)
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") channel " << c << ": GPU " << got[c] << ", CPU "
                      << expected[c] << " (texel spread " << range[c] << ")";
    }
  });
  EXPECT_EQ(failures, 0);
  EXPECT_GT(mirror_pixels, 3000) << "the floor should cover a good part of the image";
  EXPECT_GT(background_pixels, 3000);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 1e-3f) << "median relative error";
}

// glTF's doubleSided (false by default): the floor seen from below is culled, so the background
// shows through; double-sided, it is a mirror whose normal faces the viewer, (0, -1, 0).
TEST(RenderOracle, BackFacesAreCulledUnlessDoubleSided) {
  FloorSetup setup = makeFloor();
  setup.camera.eye = glm::vec3(0.0f, -2.0f, 0.0f);
  setup.camera.target = glm::vec3(0.0f, -1.5f, -3.0f);
  ImageRGB envmap = makeTestEnvmap(256);
  render::CameraFrame frame = render::makeCameraFrame(setup.camera, kWidth, kHeight, 0.01f);
  for (bool double_sided : {false, true}) {
    setup.scene.materials[0].double_sided = double_sided;
    ImageRGB image = renderNone(setup.scene, envmap, setup.camera);
    int floor_pixels = 0, failures = 0;
    forEachUnambiguousPixel(frame, [&](int x, int y, glm::vec3 d, bool on_floor) {
      glm::vec3 range;
      const glm::vec3 expected =
          expectedRadiance(setup, envmap, d, on_floor && double_sided, glm::vec3(0, -1, 0), &range);
      floor_pixels += on_floor;
      for (int c = 0; c < 3; ++c)
        if (!withinTolerance(image.at(x, y)[c], expected[c], range[c]) && ++failures <= 3)
          ADD_FAILURE() << (double_sided ? "double" : "single") << "-sided, pixel (" << x << ", " << y
                        << ") channel " << c << ": GPU " << image.at(x, y)[c] << ", CPU " << expected[c];
    });
    EXPECT_EQ(failures, 0) << (double_sided ? "double-sided" : "single-sided");
    EXPECT_GT(floor_pixels, 3000) << "the floor, seen from below, should cover a good part of the image";
  }
}

TEST(RenderOracle, SameSceneRendersIdenticallyTwice) {
  FloorSetup setup = makeFloor();
  ImageRGB envmap = makeTestEnvmap(256);
  ImageRGB first = renderNone(setup.scene, envmap, setup.camera);
  ImageRGB second = renderNone(setup.scene, envmap, setup.camera);
  ASSERT_EQ(first.texels.size(), second.texels.size());
  EXPECT_TRUE(first.texels == second.texels) << "two renders of the same input differ";
}

TEST(RenderOracle, DiffuseSurfaceUnderConstantEnvmapIsAlbedoTimesRadiance) {
  // White furnace: irradiance / pi of a constant radiance c is c, so a diffuse pixel is albedo * c.
  FloorSetup setup = makeFloor();
  const glm::vec3 albedo(0.5f, 0.25f, 1.0f);
  const glm::vec3 corners[4] = {{-2, -1, -1}, {2, -1, -1}, {2, -1, -6}, {-2, -1, -6}};
  scene::Scene diffuse = makeQuadScene(corners, glm::vec3(0, 1, 0), albedo, /*metallic=*/0.0f);
  ImageRGB envmap(64, 32);
  const glm::vec3 radiance(0.5f, 1.0f, 2.0f);
  for (int i = 0; i < 64 * 32; ++i)
    for (int c = 0; c < 3; ++c) envmap.texels[3 * i + c] = radiance[c];
  ImageRGB image = renderNone(diffuse, envmap, setup.camera, shared::kMirrorMetallic);
  render::CameraFrame frame = render::makeCameraFrame(setup.camera, kWidth, kHeight, 0.01f);
  int checked = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (classify(frame, x, y) != PixelClass::kMirror) continue;
      ++checked;
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(image.at(x, y)[c], albedo[c] * radiance[c], 1e-4f) << x << "," << y;
    }
  EXPECT_GT(checked, 3000);
}

}  // namespace
}  // namespace isd::test
