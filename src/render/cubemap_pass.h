// The cube-map baseline (`--method cubemap`): an environment baked into a mip-mapped cube map and
// sampled with textureGrad at the reflected ray using the curvature pass's analytic dr/dx, dr/dy,
// with 16x anisotropic filtering where the device has it (shaders/cubemap.comp).
#pragma once

#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/image.h"
#include "render/compute_pass.h"
#include "render/curvature_pass.h"
#include "render/gbuffer_pass.h"
#include "render/pixel_lists.h"
#include "shared.h"

namespace isd::render {

// RGBA32F faces in Vulkan's order (+X, -X, +Y, -Y, +Z, -Z), each mip level's six faces one after
// another; levels[0] is size x size, each next level is the 2x2 box average of the previous.
struct CubeFaces {
  int size = 0;
  std::vector<std::vector<float>> levels;
};

// The world direction through the centre of texel (i, j) (column, row from the top) of `face`,
// by Vulkan's cube-map selection rules (the inverse of the major-axis projection).
glm::vec3 cubeTexelDirection(int face, int i, int j, int size);

// Bakes radiance(direction) at every texel centre of mip 0 and box-filters the chain.
CubeFaces bakeCube(int size, const std::function<glm::vec3(glm::vec3)>& radiance);

class CubemapPass {
 public:
  CubemapPass(gpu::Context& context, const GbufferPass& gbuffer, const CurvaturePass& curvature,
              const gpu::Image& output, const PixelLists& lists, const CubeFaces& faces);

  void record(VkCommandBuffer cmd) const;
  float anisotropy() const { return anisotropy_; }

 private:
  uint32_t width_, height_;
  const PixelLists& lists_;
  shared::CubemapPush push_{};
  float anisotropy_ = 1.0f;
  gpu::Image cube_;
  gpu::DeviceHandle<VkSampler> sampler_;
  ComputePass pass_;
};

}  // namespace isd::render
