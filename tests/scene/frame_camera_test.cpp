// frameCamera: the whole bounding box is inside the view for scenes from 14 cm to 64 units.
#include <cmath>

#include <gtest/gtest.h>

#include "io/expect_error.h"
#include "scene/gltf_loader.h"

namespace {

// Largest angle (degrees) off the view axis, vertically and horizontally, of the box corners.
void cornerAngles(const isd::scene::Camera& camera, const glm::vec3& low, const glm::vec3& high, float& vertical,
                  float& horizontal) {
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::vec3 up = glm::cross(right, forward);
  vertical = horizontal = 0.0f;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? high.x : low.x, (corner & 2) ? high.y : low.y, (corner & 4) ? high.z : low.z);
    const glm::vec3 d = p - camera.eye;
    const float depth = glm::dot(d, forward);
    ASSERT_GT(depth, 0.0f) << "corner behind the camera";
    vertical = std::max(vertical, glm::degrees(std::atan(std::abs(glm::dot(d, up)) / depth)));
    horizontal = std::max(horizontal, glm::degrees(std::atan(std::abs(glm::dot(d, right)) / depth)));
  }
}

TEST(FrameCamera, WholeBoxIsInViewAtEveryScale) {
  struct Box {
    glm::vec3 low, high;
  };
  // PicaPicaRobot-sized (14 cm, off-centre), unit, teapot-sized (64 units), and a flat box.
  const Box boxes[] = {{{0.30f, 0.10f, -0.05f}, {0.438f, 0.203f, 0.052f}},
                       {{-1, -1, -1}, {1, 1, 1}},
                       {{-32.1f, 0, -20}, {32.2f, 31.5f, 20}},
                       {{-3, -0.01f, -3}, {3, 0.01f, 3}}};
  for (const Box& box : boxes) {
    isd::scene::Scene scene;
    scene.bbox_min = box.low;
    scene.bbox_max = box.high;
    const auto camera = isd::scene::frameCamera(scene, 40.0f);
    EXPECT_EQ(camera.yfov_degrees, 40.0f);
    EXPECT_LT(glm::normalize(camera.target - camera.eye).z, -0.9f);  // from the front, down -Z
    EXPECT_GT(camera.eye.y, camera.target.y);                          // slightly above
    float vertical = 0, horizontal = 0;
    cornerAngles(camera, box.low, box.high, vertical, horizontal);
    EXPECT_LE(vertical, 20.0f);
    // A 1:1 image has a 40-degree horizontal view too; wider images only see more.
    EXPECT_LE(horizontal, 20.0f);
    // ...and the box is not tiny in the view: it fills a good part of it.
    EXPECT_GT(std::max(vertical, horizontal), 10.0f);
  }
}

TEST(FrameCamera, DegenerateBoxStillGivesAUsableCamera) {
  isd::scene::Scene scene;
  scene.bbox_min = scene.bbox_max = glm::vec3(2, 3, 4);
  const auto camera = isd::scene::frameCamera(scene, 45.0f);
  EXPECT_GT(glm::length(camera.eye - camera.target), 0.0f);
  EXPECT_EQ(camera.target, glm::vec3(2, 3, 4));
}

TEST(FrameCamera, RejectsImpossibleFieldOfView) {
  isd::scene::Scene scene;
  for (float fov : {0.0f, -10.0f, 180.0f, NAN})
    ISD_EXPECT_ERROR(isd::scene::frameCamera(scene, fov), isd::ExitCode::kUsage, "field of view");
}

}  // namespace
