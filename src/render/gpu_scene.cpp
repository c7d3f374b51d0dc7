#include "render/gpu_scene.h"

#include <algorithm>
#include <numeric>

#include "core/error.h"
#include "shared.h"

namespace isd::render {

GpuScene uploadScene(gpu::Context& context, const scene::Scene& scene) {
  if (scene.indices.empty()) throw Error(ExitCode::kBadScene, scene.source + ": the scene has no triangles to draw");
  GpuScene gpu_scene;

  // Group triangles by material (stable, so the order inside a material is kept).
  const size_t triangle_count = scene.triangleCount();
  std::vector<uint32_t> order(triangle_count);
  std::iota(order.begin(), order.end(), 0u);
  auto material_of = [&](uint32_t triangle) { return scene.vertices[scene.indices[3 * triangle]].material; };
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return material_of(a) < material_of(b); });
  std::vector<uint32_t> indices;
  indices.reserve(scene.indices.size());
  for (size_t i = 0; i < order.size(); ++i) {
    uint32_t triangle = order[i];
    if (i == 0 || material_of(triangle) != material_of(order[i - 1]))
      gpu_scene.draws.push_back({static_cast<uint32_t>(indices.size()), 0,
                                 scene.materials.at(material_of(triangle)).double_sided});
    for (int corner = 0; corner < 3; ++corner) indices.push_back(scene.indices[3 * triangle + corner]);
    gpu_scene.draws.back().index_count += 3;
  }

  std::vector<shared::GpuMaterial> materials;
  for (const auto& material : scene.materials) {
    shared::GpuMaterial gpu_material;
    gpu_material.base_color = material.base_color;
    gpu_material.metallic_roughness =
        glm::vec4(material.metallic, material.roughness, static_cast<float>(material.base_color_texture), 0.0f);
    materials.push_back(gpu_material);
  }

  gpu_scene.vertices = gpu::Buffer::createWithData(context, scene.vertices.data(),
                                                   scene.vertices.size() * sizeof(scene::Vertex),
                                                   VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  gpu_scene.indices = gpu::Buffer::createWithData(context, indices.data(), indices.size() * sizeof(uint32_t),
                                                  VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  gpu_scene.materials = gpu::Buffer::createWithData(context, materials.data(),
                                                    materials.size() * sizeof(shared::GpuMaterial),
                                                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

  const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  for (const auto& texture : scene.textures) {
    gpu_scene.textures.emplace_back(context, texture.width, texture.height, VK_FORMAT_R8G8B8A8_SRGB, usage);
    gpu::uploadImage(context, gpu_scene.textures.back(), texture.rgba8.data(), texture.rgba8.size());
  }
  if (gpu_scene.textures.empty()) {
    const uint8_t white[4] = {255, 255, 255, 255};
    gpu_scene.textures.emplace_back(context, 1, 1, VK_FORMAT_R8G8B8A8_SRGB, usage);
    gpu::uploadImage(context, gpu_scene.textures.back(), white, sizeof(white));
  }
  gpu_scene.texture_sampler = gpu::createSampler(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT,
                                                 VK_SAMPLER_ADDRESS_MODE_REPEAT);
  return gpu_scene;
}

}  // namespace isd::render
