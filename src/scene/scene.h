// The renderer's view of a glTF scene: every drawn mesh primitive flattened into world space
// (node transforms applied, winding fixed for mirrored transforms), one material table, the
// scene's cameras and its world bounding box. Vulkan-free, so it is loaded and tested on its own.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace isd::scene {

// One vertex of the flattened triangle list, world space. `surface_id` numbers each drawn
// (node, primitive) pair from 1 (0 means background in the G-buffer); the curvature pass uses it
// to refuse finite differences across different surfaces.
struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;  // unit length
  glm::vec2 uv;      // TEXCOORD_0, or (0, 0) when absent
  uint32_t material;
  uint32_t surface_id;
};
static_assert(sizeof(Vertex) == 40, "Vertex layout is mirrored by the G-buffer vertex input");

// Decoded base-colour texture, RGBA8, sRGB-encoded as glTF requires, row 0 at the top.
struct Texture {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba8;
};

struct Material {
  std::string name;
  glm::vec4 base_color{1.0f};  // baseColorFactor (linear)
  float metallic = 1.0f;       // metallicFactor
  float roughness = 1.0f;      // roughnessFactor
  int base_color_texture = -1; // index into Scene::textures, or -1
  bool double_sided = false;   // doubleSided: false culls back faces (glTF's default)
};

// A pinhole camera: vertical field of view in degrees, up is the camera's own up vector.
struct Camera {
  std::string name;
  glm::vec3 eye{0.0f};
  glm::vec3 target{0.0f, 0.0f, -1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float yfov_degrees = 45.0f;
};

struct Scene {
  std::string source;  // file name (or "default scene") for messages
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangle list into `vertices`
  std::vector<Material> materials;  // never empty: a default material is appended when needed
  std::vector<Texture> textures;
  std::vector<Camera> cameras;      // the glTF's own cameras, in node order
  std::vector<std::string> warnings;  // skipped primitives etc., each naming what was skipped
  glm::vec3 bbox_min{0.0f};
  glm::vec3 bbox_max{0.0f};
  uint32_t surface_count = 0;

  size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace isd::scene
