// The default scene GLB goes through the real glTF loader and comes out as described in
// content/default_scene.h: every surface a mirror, the expected triangle count, the camera, and
// everything inside [-3, 3]^3.
#include <cmath>

#include <gtest/gtest.h>

#include "content/default_scene.h"
#include "scene/gltf_loader.h"

namespace {

TEST(DefaultSceneLoads, ThroughTheGltfLoader) {
  const std::vector<uint8_t> glb = isd::content::makeDefaultSceneGlb();
  const isd::scene::Scene scene = isd::scene::loadGltfFromMemory(glb, "", "default scene");
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();

  // Triangles, from the generator's tessellations: large sphere 96x192, three medium 48x96,
  // 30 tiny 10x20 (2 per quad each), torus 128x48, floor 192x192.
  const size_t expected = 2 * (96 * 192 + 3 * 48 * 96 + 30 * 10 * 20 + 128 * 48 + 192 * 192);
  EXPECT_EQ(scene.triangleCount(), expected);
  // 1 large + 3 medium + tiny ones + torus + floor, each its own surface.
  EXPECT_EQ(scene.surface_count, 1u + 3u + isd::content::kDefaultTinySphereCount + 1u + 1u);

  const float extent = isd::content::kDefaultSceneHalfExtent;
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_GE(scene.bbox_min[axis], -extent);
    EXPECT_LE(scene.bbox_max[axis], extent);
  }
  EXPECT_GT(scene.bbox_max.x - scene.bbox_min.x, 5.0f);  // the floor spans the box

  ASSERT_EQ(scene.materials.size(), 4u);
  for (const auto& material : scene.materials) {
    EXPECT_EQ(material.metallic, 1.0f);
    EXPECT_EQ(material.roughness, 0.0f);
  }
  ASSERT_EQ(scene.cameras.size(), 1u);
  const auto& camera = scene.cameras[0];
  EXPECT_NEAR(camera.yfov_degrees, isd::content::kDefaultCameraYfovDegrees, 1e-4f);
  // Looks down -Z (towards the scene) from in front and above, with +Y up.
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  EXPECT_LT(forward.z, -0.8f);
  EXPECT_GT(camera.eye.y, 0.0f);
  EXPECT_GT(camera.up.y, 0.9f);

  // Spheres (surfaces whose extents are equal on all three axes) range from one large to many
  // tiny ones a few pixels across at 640x480 through the scene's own camera.
  std::vector<glm::vec3> low(scene.surface_count + 1, glm::vec3(1e9f)), high(scene.surface_count + 1, glm::vec3(-1e9f));
  for (const auto& vertex : scene.vertices) {
    low[vertex.surface_id] = glm::min(low[vertex.surface_id], vertex.position);
    high[vertex.surface_id] = glm::max(high[vertex.surface_id], vertex.position);
  }
  float largest_radius = 0.0f, smallest_pixels = 1e9f, largest_tiny_pixels = 0.0f;
  int spheres = 0, tiny_spheres = 0;
  const float pixel_angle = 2.0f * std::tan(glm::radians(camera.yfov_degrees) / 2) / 480.0f;
  for (uint32_t id = 1; id <= scene.surface_count; ++id) {
    const glm::vec3 extent = high[id] - low[id];
    if (std::abs(extent.x - extent.y) > 0.01f * extent.y || std::abs(extent.z - extent.y) > 0.01f * extent.y) continue;
    ++spheres;
    const float radius = extent.y / 2;
    const glm::vec3 centre = (low[id] + high[id]) / 2.0f;
    const float diameter_pixels = 2 * radius / (glm::length(centre - camera.eye) * pixel_angle);
    largest_radius = std::max(largest_radius, radius);
    smallest_pixels = std::min(smallest_pixels, diameter_pixels);
    if (diameter_pixels < 8.0f) {
      ++tiny_spheres;
      largest_tiny_pixels = std::max(largest_tiny_pixels, diameter_pixels);
    }
  }
  EXPECT_EQ(spheres, 1 + 3 + isd::content::kDefaultTinySphereCount);
  EXPECT_NEAR(largest_radius, 1.0f, 1e-3f);
  EXPECT_EQ(tiny_spheres, isd::content::kDefaultTinySphereCount);
  EXPECT_GT(smallest_pixels, 1.5f);  // still covers a pixel centre or two
  EXPECT_LT(largest_tiny_pixels, 7.0f);
}

}  // namespace
