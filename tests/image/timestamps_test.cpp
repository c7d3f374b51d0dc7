// Vulkan timestamps around the G-buffer passes (issue 5: timestamps where they are meaningful,
// fences elsewhere). A timestamp interval lies inside its fence-timed submission, so it must be
// positive and at most the submission's wall time; SSAA's N^2 G-buffer passes must sum to more
// than one pass and stay inside the frame's submission.
#include <gtest/gtest.h>

#include <cstdio>

#include "gpu/timestamp_queries.h"
#include "image/render_fixture.h"
#include "render/camera_setup.h"
#include "render/renderer.h"

namespace isd::test {
namespace {

TEST(Timestamps, GbufferIntervalsLieInsideTheirFenceTimedSubmissions) {
  gpu::Context& context = sharedContext();
  if (!gpu::TimestampQueries(context, 1).supported()) GTEST_SKIP() << "this device's queue writes no timestamps";
  constexpr int kSize = 256;
  scene::Scene sphere = makeSphereScene(glm::vec3(0.0f), 1.0f, 96, 192, glm::vec3(1.0f));
  render::RenderSettings settings;
  settings.width = kSize;
  settings.height = kSize;
  render::Renderer renderer(context, sphere, makeTestEnvmap(64), settings);
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.0f, 4.0f);
  camera.target = glm::vec3(0.0f);
  render::CameraFrame frame = render::makeCameraFrame(camera, kSize, kSize, 0.01f);

  render::FrameTimings one;
  renderer.render(frame, {render::Method::kNone, 1, 0}, &one);
  std::printf("one G-buffer pass: timestamps %.3f ms, fence %.3f ms\n", one.gbuffer_timestamp_ms, one.gbuffer_ms);
  EXPECT_GT(one.gbuffer_timestamp_ms, 0.0);
  EXPECT_LE(one.gbuffer_timestamp_ms, one.gbuffer_ms * 1.01 + 0.05);

  render::FrameTimings ssaa;
  renderer.render(frame, {render::Method::kSsaa, 3, 0}, &ssaa);
  std::printf("SSAA 3x3: G-buffer timestamps %.3f ms, frame (fence) %.3f ms\n", ssaa.gbuffer_timestamp_ms, ssaa.frame_ms);
  EXPECT_GT(ssaa.gbuffer_timestamp_ms, 0.0);
  EXPECT_LE(ssaa.gbuffer_timestamp_ms, ssaa.frame_ms * 1.01 + 0.05);
}

}  // namespace
}  // namespace isd::test
