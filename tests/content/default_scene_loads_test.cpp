// The default scene GLB goes through the real glTF loader and comes out as described in
// content/default_scene.h: every surface a mirror, the expected triangle count, the camera, and
// everything inside [-3, 3]^3.
#include <gtest/gtest.h>

#include "content/default_scene.h"
#include "scene/gltf_loader.h"

namespace {

TEST(DefaultSceneLoads, ThroughTheGltfLoader) {
  const std::vector<uint8_t> glb = isd::content::makeDefaultSceneGlb();
  const isd::scene::Scene scene = isd::scene::loadGltfFromMemory(glb, "", "default scene");
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();

  // Triangles, from the generator's tessellations: large sphere 96x192, three medium 48x96,
  // 30 tiny 10x20 (2 per quad each), torus 128x48, floor 384x384.
  const size_t expected = 2 * (96 * 192 + 3 * 48 * 96 + 30 * 10 * 20 + 128 * 48 + 384 * 384);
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

  // Sphere radii span a factor of at least 20 (large 1.0, tiny 0.02-0.05): check via the spread
  // of surface extents.
  std::vector<glm::vec3> low(scene.surface_count + 1, glm::vec3(1e9f)), high(scene.surface_count + 1, glm::vec3(-1e9f));
  for (const auto& vertex : scene.vertices) {
    low[vertex.surface_id] = glm::min(low[vertex.surface_id], vertex.position);
    high[vertex.surface_id] = glm::max(high[vertex.surface_id], vertex.position);
  }
  float smallest = 1e9f, largest = 0.0f;
  for (uint32_t id = 1; id <= scene.surface_count; ++id) {
    const float size = high[id].y - low[id].y;
    smallest = std::min(smallest, size);
    largest = std::max(largest, size);
  }
  EXPECT_GT(largest / smallest, 20.0f);
}

}  // namespace
