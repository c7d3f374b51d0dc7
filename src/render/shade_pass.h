// The deferred shading pass of `--method none` (shaders/shade.comp): background = envmap along the
// camera ray, mirror = base colour x envmap along the reflected ray, diffuse = SH irradiance.
#pragma once

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "render/envmap_texture.h"
#include "render/gbuffer_pass.h"
#include "shared.h"

namespace isd::render {

class ShadePass {
 public:
  ShadePass(gpu::Context& context, const GbufferPass& gbuffer, const EnvmapTexture& envmap, const gpu::Image& output);

  // Uniforms are host-visible and read at execution: set them before submitting.
  void setUniforms(const shared::ShadeUniforms& uniforms);
  void record(VkCommandBuffer cmd) const;

 private:
  uint32_t width_, height_;
  gpu::Buffer uniforms_;
  gpu::DeviceHandle<VkDescriptorSetLayout> set_layout_;
  gpu::DeviceHandle<VkPipelineLayout> pipeline_layout_;
  gpu::DeviceHandle<VkPipeline> pipeline_;
  gpu::DescriptorSet descriptors_;
};

}  // namespace isd::render
