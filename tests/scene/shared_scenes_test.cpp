// Every scene in ../shared/assets/scenes loads with the triangle count SOURCES.md states (counted
// there independently, from the drawn meshes' index or vertex counts) and a sane bounding box.
// Load times are printed for the README.
#include <chrono>
#include <cstdio>

#include <gtest/gtest.h>

#include "scene/gltf_loader.h"

namespace {

struct SharedScene {
  const char* file;  // under scenes/
  size_t triangles;
  glm::vec3 bbox_size;  // SOURCES.md "world bbox size"
  size_t textures;      // decoded base-colour textures
};

constexpr SharedScene kSharedScenes[] = {
    {"primitives/primitives.gltf", 3636, {5.45f, 2.41f, 3.58f}, 0},
    {"teapot/teapot.gltf", 9128, {64.3f, 31.5f, 40.0f}, 0},
    {"Suzanne/suzi.glb", 15744, {1.86f, 1.34f, 1.12f}, 0},
    {"DamagedHelmet/DamagedHelmet.gltf", 15452, {1.89f, 1.80f, 2.00f}, 1},
    {"ToyCar/ToyCar.gltf", 108936, {1.71f, 0.67f, 1.73f}, 2},
    {"PicaPicaRobot/scene.gltf", 86739, {0.138f, 0.103f, 0.102f}, 0},
};

class SharedSceneTest : public ::testing::TestWithParam<SharedScene> {};

TEST_P(SharedSceneTest, LoadsWithStatedTriangleCountAndBounds) {
  const SharedScene& expected = GetParam();
  const std::filesystem::path path = std::filesystem::path(ISD_SHARED_ASSETS_DIR) / "scenes" / expected.file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared asset not present: " << path;

  const auto start = std::chrono::steady_clock::now();
  const isd::scene::Scene scene = isd::scene::loadGltfFile(path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ timing ] %s: %zu triangles, %zu vertices, %zu textures, loaded in %.0f ms\n", expected.file,
              scene.triangleCount(), scene.vertices.size(), scene.textures.size(), seconds * 1e3);
  for (const auto& warning : scene.warnings) std::printf("[ warning] %s\n", warning.c_str());

  EXPECT_EQ(scene.triangleCount(), expected.triangles);
  const glm::vec3 size = scene.bbox_max - scene.bbox_min;
  for (int axis = 0; axis < 3; ++axis) {
    // SOURCES.md gives 3 significant digits: allow 1% plus the rounding of the last digit.
    EXPECT_NEAR(size[axis], expected.bbox_size[axis], 0.01f * expected.bbox_size[axis] + 0.005f) << "axis " << axis;
  }
  EXPECT_EQ(scene.textures.size(), expected.textures);
  EXPECT_TRUE(scene.cameras.empty());  // SOURCES.md: none of the shared scenes defines cameras
  EXPECT_FALSE(scene.materials.empty());
  for (const auto& vertex : scene.vertices) {
    ASSERT_NEAR(glm::length(vertex.normal), 1.0f, 1e-4f);
    ASSERT_LT(vertex.material, scene.materials.size());
    ASSERT_GE(vertex.surface_id, 1u);
    ASSERT_LE(vertex.surface_id, scene.surface_count);
  }
  for (uint32_t index : scene.indices) ASSERT_LT(index, scene.vertices.size());
  for (const auto& texture : scene.textures)
    EXPECT_EQ(texture.rgba8.size(), static_cast<size_t>(texture.width) * texture.height * 4);
}

INSTANTIATE_TEST_SUITE_P(All, SharedSceneTest, ::testing::ValuesIn(kSharedScenes), [](const auto& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('/'));
  return name;
});

}  // namespace
