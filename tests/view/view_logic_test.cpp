// The viewer's display-free logic: the mouse camera, the split-screen composition and key handling.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>
#include <glm/glm.hpp>

#include "view/orbit_camera.h"
#include "view/split_view.h"
#include "view/view_controls.h"

namespace isd::view {
namespace {

scene::Camera startCamera() {
  scene::Camera camera;
  camera.eye = glm::vec3(0.3f, 1.7f, 6.2f);
  camera.target = glm::vec3(0.0f, 0.4f, 0.0f);
  camera.up = glm::vec3(0, 1, 0);
  camera.yfov_degrees = 40.0f;
  return camera;
}

TEST(OrbitCamera, UnmovedAndResetCamerasAreBitForBitTheStart) {
  OrbitCamera camera(startCamera());
  EXPECT_EQ(camera.camera().eye, startCamera().eye);
  camera.orbit(40, -25);
  camera.zoom(2);
  camera.pan(10, 5, 240);
  EXPECT_NE(camera.camera().eye, startCamera().eye);
  camera.reset();
  EXPECT_EQ(camera.camera().eye, startCamera().eye);
  EXPECT_EQ(camera.camera().target, startCamera().target);
}

TEST(OrbitCamera, OrbitKeepsTheDistanceAndTheTarget) {
  OrbitCamera camera(startCamera());
  const float distance = glm::length(startCamera().eye - startCamera().target);
  camera.orbit(120, 80);
  EXPECT_NEAR(glm::length(camera.camera().eye - camera.camera().target), distance, 1e-4f * distance);
  EXPECT_EQ(camera.camera().target, startCamera().target);
}

TEST(OrbitCamera, TiltStopsShortOfThePoles) {
  OrbitCamera camera(startCamera());
  camera.orbit(0, 100000);  // far past straight up
  const glm::vec3 offset = glm::normalize(camera.camera().eye - camera.camera().target);
  EXPECT_LT(offset.y, 0.999f);  // the view direction never becomes parallel to up
  EXPECT_GT(offset.y, 0.99f);
}

TEST(OrbitCamera, PanMovesEyeAndTargetTogetherAndZoomApproaches) {
  OrbitCamera camera(startCamera());
  camera.pan(30, -12, 240);
  const glm::vec3 eye_shift = camera.camera().eye - startCamera().eye;
  const glm::vec3 target_shift = camera.camera().target - startCamera().target;
  EXPECT_LT(glm::length(eye_shift - target_shift), 1e-5f);
  EXPECT_GT(glm::length(eye_shift), 0.0f);
  const float before = glm::length(camera.camera().eye - camera.camera().target);
  camera.zoom(3);
  EXPECT_LT(glm::length(camera.camera().eye - camera.camera().target), before);
}

ImageRGB filled(int width, int height, float value) {
  ImageRGB image(width, height);
  std::fill(image.texels.begin(), image.texels.end(), value);
  return image;
}

TEST(SplitView, ColumnsLeftOfTheDividerComeFromTheLeftImage) {
  const ImageRGB split = composeSplit(filled(8, 3, 1.0f), filled(8, 3, 2.0f), 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(split.at(x, y)[1], x < 3 ? 1.0f : 2.0f) << x << "," << y;
  EXPECT_EQ(composeSplit(filled(4, 2, 1.0f), filled(4, 2, 2.0f), -5).at(0, 0)[0], 2.0f);  // clamped
  EXPECT_EQ(composeSplit(filled(4, 2, 1.0f), filled(4, 2, 2.0f), 99).at(3, 1)[0], 1.0f);
}

TEST(SplitView, OverlaysAreDrawnOnlyWhereAsked) {
  const ImageRGB black = filled(64, 48, 0.0f);
  const std::vector<uint8_t> plain = displayBytes(black, 1.0f, Overlays{});
  EXPECT_TRUE(std::all_of(plain.begin(), plain.end(), [](uint8_t b) { return b == 0; }));
  Overlays divider;
  divider.divider_x = 20;
  const std::vector<uint8_t> with_divider = displayBytes(black, 1.0f, divider);
  EXPECT_EQ(with_divider[(10 * 64 + 20) * 3], 255);  // the line
  EXPECT_EQ(with_divider[(10 * 64 + 30) * 3], 0);     // elsewhere untouched
  Overlays magnifier;
  magnifier.magnifier_x = 10;
  magnifier.magnifier_y = 10;
  const std::vector<uint8_t> with_magnifier = displayBytes(black, 1.0f, magnifier);
  EXPECT_GT(std::count(with_magnifier.begin(), with_magnifier.end(), 255), 0);  // its frame
}

TEST(ViewControls, FTogglesTheFootprintAndAsksForARender) {
  ViewControls controls(1);
  ViewState state;
  OrbitCamera camera(startCamera());
  InputEvents events;
  events.keys.push_back({GLFW_KEY_F, 0});
  ControlResult first = controls.apply(events, 640, 480, state, camera);
  EXPECT_EQ(state.footprint_scale, 2);
  EXPECT_TRUE(first.render);
  controls.apply(events, 640, 480, state, camera);
  EXPECT_EQ(state.footprint_scale, 1);
}

}  // namespace
}  // namespace isd::view
