// A scene's geometry, materials and base-colour textures in device memory. Indices are regrouped
// by material so each draw has one material (its texture index is then dynamically uniform).
#pragma once

#include <vector>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/image.h"
#include "scene/scene.h"

namespace isd::render {

struct DrawRange {
  uint32_t first_index;
  uint32_t index_count;
  bool double_sided;  // the material's: back faces drawn (normal flipped) rather than culled
};

struct GpuScene {
  gpu::Buffer vertices;
  gpu::Buffer indices;
  gpu::Buffer materials;  // shared::GpuMaterial[]
  std::vector<gpu::Image> textures;  // at least one (a 1x1 white texture when the scene has none)
  gpu::DeviceHandle<VkSampler> texture_sampler;
  std::vector<DrawRange> draws;
};

GpuScene uploadScene(gpu::Context& context, const scene::Scene& scene);

}  // namespace isd::render
