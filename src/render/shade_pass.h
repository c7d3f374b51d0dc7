// The deferred shading pass of `--method none` and of each SSAA sample (shaders/shade.comp):
// background = envmap along the camera ray, mirror = base colour x envmap along the reflected
// ray, diffuse = SH irradiance. With ShadePush::accumulate.z it lists the mirror pixels instead.
#pragma once

#include "gpu/buffer.h"
#include "gpu/image.h"
#include "render/compute_pass.h"
#include "render/envmap_texture.h"
#include "render/gbuffer_pass.h"
#include "render/pixel_lists.h"
#include "shared.h"

namespace isd::render {

class ShadePass {
 public:
  // `uniforms` is the frame's ShadeUniforms buffer (host visible, written before each submit).
  ShadePass(gpu::Context& context, const GbufferPass& gbuffer, const gpu::Buffer& uniforms,
            const EnvmapTexture& envmap, const gpu::Image& output, const PixelLists& lists);

  void record(VkCommandBuffer cmd, const shared::ShadePush& push) const;

 private:
  uint32_t width_, height_;
  ComputePass pass_;
};

}  // namespace isd::render
