#include "image/render_fixture.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isd::test {

gpu::Context& sharedContext() {
  static std::unique_ptr<gpu::Context> context = [] {
    gpu::ContextOptions options;
    options.force_validation = true;
    options.quiet = true;
    return std::make_unique<gpu::Context>(options);
  }();
  return *context;
}

ImageRGB makeTestEnvmap(int width) {
  ImageRGB image(width, width / 2);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      float u = (x + 0.5f) / image.width, v = (y + 0.5f) / image.height;
      float* texel = image.at(x, y);
      texel[0] = 0.2f + 0.8f * u;
      texel[1] = 0.1f + 0.9f * (1.0f - v);
      texel[2] = 0.5f + 0.5f * std::sin(12.0f * u) * std::cos(7.0f * v);
      if (((x / 8) + (y / 8)) % 2 == 0) texel[0] += 1.5f;  // sharp checker detail
    }
  image.at(width / 3, image.height / 4)[1] = 50.0f;  // one bright texel
  return image;
}

scene::Scene makeQuadScene(const glm::vec3 corners[4], glm::vec3 normal, glm::vec3 base_color, float metallic) {
  scene::Scene scene;
  scene.source = "test quad";
  const glm::vec2 uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) scene.vertices.push_back({corners[i], glm::normalize(normal), uvs[i], 0u, 1u});
  scene.indices = {0, 1, 2, 0, 2, 3};
  scene::Material material;
  material.name = "quad";
  material.base_color = glm::vec4(base_color, 1.0f);
  material.metallic = metallic;
  material.roughness = 0.0f;
  scene.materials.push_back(material);
  scene.bbox_min = glm::min(glm::min(corners[0], corners[1]), glm::min(corners[2], corners[3]));
  scene.bbox_max = glm::max(glm::max(corners[0], corners[1]), glm::max(corners[2], corners[3]));
  scene.surface_count = 1;
  return scene;
}

scene::Scene makeSphereScene(glm::vec3 centre, float radius, int rings, int segments, glm::vec3 base_color) {
  scene::Scene scene;
  scene.source = "test sphere";
  for (int i = 0; i <= rings; ++i) {
    float theta = std::numbers::pi_v<float> * i / rings;
    for (int j = 0; j <= segments; ++j) {
      float phi = 2.0f * std::numbers::pi_v<float> * j / segments;
      glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      scene.vertices.push_back({centre + radius * n, n, glm::vec2(float(j) / segments, float(i) / rings), 0u, 1u});
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      uint32_t a = i * (segments + 1) + j, b = a + 1, c = a + segments + 1, d = c + 1;
      // Counter-clockwise seen from outside.
      scene.indices.insert(scene.indices.end(), {a, b, c, b, d, c});
    }
  scene::Material material;
  material.name = "sphere";
  material.base_color = glm::vec4(base_color, 1.0f);
  material.metallic = 1.0f;
  material.roughness = 0.0f;
  scene.materials.push_back(material);
  scene.bbox_min = centre - glm::vec3(radius);
  scene.bbox_max = centre + glm::vec3(radius);
  scene.surface_count = 1;
  return scene;
}

glm::vec3 sampleEquirectCpu(const ImageRGB& envmap, glm::vec3 d, glm::vec3* texel_range) {
  d = glm::normalize(d);
  double u = 0.5 + std::atan2(d.x, -d.z) / (2.0 * std::numbers::pi);
  double v = std::acos(std::clamp<double>(d.y, -1.0, 1.0)) / std::numbers::pi;
  double px = u * envmap.width - 0.5, py = v * envmap.height - 0.5;
  double fx = std::floor(px), fy = std::floor(py);
  double tx = px - fx, ty = py - fy;
  auto texel = [&](int x, int y) {
    x = ((x % envmap.width) + envmap.width) % envmap.width;
    y = std::clamp(y, 0, envmap.height - 1);
    const float* t = envmap.at(x, y);
    return glm::dvec3(t[0], t[1], t[2]);
  };
  int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  glm::dvec3 a = texel(x0, y0), b = texel(x0 + 1, y0), c = texel(x0, y0 + 1), e = texel(x0 + 1, y0 + 1);
  if (texel_range) {
    // The spread over the 4x4 texels around the sample: a lookup position off by a fraction of a
    // texel may blend the neighbouring cell, so its spread bounds the change too.
    glm::dvec3 lo(1e30), hi(-1e30);
    for (int dy = -1; dy <= 2; ++dy)
      for (int dx = -1; dx <= 2; ++dx) {
        lo = glm::min(lo, texel(x0 + dx, y0 + dy));
        hi = glm::max(hi, texel(x0 + dx, y0 + dy));
      }
    *texel_range = glm::vec3(hi - lo);
  }
  glm::dvec3 top = a * (1 - tx) + b * tx, bottom = c * (1 - tx) + e * tx;
  return glm::vec3(top * (1 - ty) + bottom * ty);
}

}  // namespace isd::test
