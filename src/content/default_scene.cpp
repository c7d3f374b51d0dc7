#include "default_scene.h"

#include <cmath>

#include "gltf_assembler.h"
#include "mesh_builder.h"

namespace isd::content {
namespace {

constexpr float kFloorHeight = -1.0f;

// Tiny spheres: a row across the front of the floor plus a few floating higher up, radii
// 0.008-0.027: 2-6 pixels across at 640x480 from the default camera, where a sphere's normal
// turns by 30-90 degrees per pixel.
void addTinySpheres(GltfAssembler& scene, int mesh_per_material[4]) {
  constexpr int kRowCount = 24;
  for (int i = 0; i < kRowCount; ++i) {
    const float t = static_cast<float>(i) / (kRowCount - 1);  // 0..1 left to right
    const float x = -1.9f + 3.8f * t;
    const float z = 1.9f - 0.35f * (2.0f * t - 1.0f) * (2.0f * t - 1.0f);
    const float radius = 0.008f + 0.012f * std::fmod(0.618f * static_cast<float>(i), 1.0f);
    scene.addNode("tiny_sphere_" + std::to_string(i), mesh_per_material[i % 4],
                  glm::vec3(x, kFloorHeight + radius + 0.03f, z), glm::quat(1, 0, 0, 0),
                  glm::vec3(radius));
  }
  for (int i = 0; i < kDefaultTinySphereCount - kRowCount; ++i) {
    const float t = static_cast<float>(i);
    const float radius = 0.012f + 0.003f * t;
    scene.addNode("floating_sphere_" + std::to_string(i), mesh_per_material[(i + 1) % 4],
                  glm::vec3(0.3f + 0.4f * t, 0.55f + 0.12f * std::sin(1.7f * t), -0.4f - 0.1f * t),
                  glm::quat(1, 0, 0, 0), glm::vec3(radius));
  }
}

}  // namespace

std::vector<uint8_t> makeDefaultSceneGlb() {
  GltfAssembler scene;
  const int silver = scene.addMaterial("silver_mirror", {0.95f, 0.95f, 0.95f}, 1.0f, 0.0f);
  const int gold = scene.addMaterial("gold_mirror", {1.0f, 0.78f, 0.34f}, 1.0f, 0.0f);
  const int copper = scene.addMaterial("copper_mirror", {0.95f, 0.64f, 0.54f}, 1.0f, 0.0f);
  const int blue = scene.addMaterial("blue_chrome_mirror", {0.70f, 0.80f, 0.95f}, 1.0f, 0.0f);

  // One unit sphere per tessellation level and tint; nodes scale and place them. Uniform scales
  // keep the analytic normals exact after the loader's inverse-transpose.
  const MeshData fine_sphere = makeUvSphere(96, 192);
  const MeshData medium_sphere = makeUvSphere(48, 96);
  const MeshData coarse_sphere = makeUvSphere(10, 20);  // tiny ones cover only a few pixels
  const int large_mesh = scene.addMesh("large_sphere", fine_sphere, silver);
  const int medium_gold = scene.addMesh("medium_sphere_gold", medium_sphere, gold);
  const int medium_copper = scene.addMesh("medium_sphere_copper", medium_sphere, copper);
  const int medium_blue = scene.addMesh("medium_sphere_blue", medium_sphere, blue);
  int tiny_meshes[4];
  const int tints[4] = {silver, gold, copper, blue};
  for (int i = 0; i < 4; ++i)
    tiny_meshes[i] = scene.addMesh("tiny_sphere_" + std::to_string(i), coarse_sphere, tints[i]);

  scene.addNode("large_sphere", large_mesh, {-0.9f, 0.0f, -0.6f});
  scene.addNode("medium_sphere_gold", medium_gold, {1.5f, kFloorHeight + 0.38f, 1.2f},
                glm::quat(1, 0, 0, 0), glm::vec3(0.38f));
  scene.addNode("medium_sphere_copper", medium_copper, {0.5f, kFloorHeight + 0.30f, -1.9f},
                glm::quat(1, 0, 0, 0), glm::vec3(0.30f));
  scene.addNode("medium_sphere_blue", medium_blue, {2.0f, kFloorHeight + 0.45f, -1.2f},
                glm::quat(1, 0, 0, 0), glm::vec3(0.45f));
  addTinySpheres(scene, tiny_meshes);

  // The torus stands tilted so its hole and both curvature signs face the camera.
  const int torus = scene.addMesh("torus", makeTorus(0.55f, 0.17f, 128, 48), gold);
  const glm::quat tilt = glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 1, 0)) *
                         glm::angleAxis(glm::radians(65.0f), glm::vec3(1, 0, 0));
  scene.addNode("torus", torus, {0.6f, -0.15f, 0.2f}, tilt);

  // Floor ripples: 0.6-unit concentric waves (slopes up to ~17 degrees) plus a 0.35-unit crossed
  // ripple (~10 degrees), 11 vertices per fine wavelength (192 cells over 6 units: 74k triangles,
  // which keeps 16x16 supersampling affordable on lavapipe). At 640x480 the fine ripple spans >= 6
  // pixels even at the far edge, so the surface is resolved while its reflection still turns by
  // up to ~20 degrees per pixel there: reflection aliasing, which ISD filters, rather than
  // sub-pixel geometry, which no reflection filter can recover (docs/results.md).
  RippleWaves waves;
  waves.centre = {0.4f, 0.6f};
  waves.radial_amplitude = 0.028f;
  waves.radial_wavelength = 0.6f;
  waves.fine_amplitude = 0.0095f;
  waves.fine_wavelength = 0.35f;
  const int floor = scene.addMesh(
      "rippled_floor", makeRippledSurface(kDefaultSceneHalfExtent, kFloorHeight, 192, waves), blue);
  scene.addNode("rippled_floor", floor, {0.0f, 0.0f, 0.0f});

  scene.addLookAtCamera("default_camera", {0.0f, 1.7f, 6.2f}, {0.2f, -0.1f, 0.0f},
                        kDefaultCameraYfovDegrees, 0.05f, 100.0f);
  return scene.packGlb();
}

}  // namespace isd::content
