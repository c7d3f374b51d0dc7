// The geometry pass: rasterizes the scene into the G-buffer (layouts in shaders/include/shared.h).
// Colour targets end in VK_IMAGE_LAYOUT_GENERAL, ready for compute passes to read as storage images.
#pragma once

#include "gpu/context.h"
#include "gpu/image.h"
#include "gpu/pipeline.h"
#include "render/gpu_scene.h"
#include "shared.h"

namespace isd::render {

class GbufferPass {
 public:
  static constexpr VkFormat kPositionFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  static constexpr VkFormat kNormalFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  static constexpr VkFormat kAlbedoFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

  GbufferPass(gpu::Context& context, const GpuScene& scene, uint32_t width, uint32_t height);

  void record(VkCommandBuffer cmd, const shared::GbufferPush& push) const;

  const gpu::Image& position() const { return position_; }
  const gpu::Image& normal() const { return normal_; }
  const gpu::Image& albedo() const { return albedo_; }

 private:
  void createRenderPass(gpu::Context& context);
  void createPipeline(gpu::Context& context, uint32_t texture_count);

  const GpuScene& scene_;
  uint32_t width_, height_;
  gpu::Image position_, normal_, albedo_, depth_;
  gpu::DeviceHandle<VkRenderPass> render_pass_;
  gpu::DeviceHandle<VkFramebuffer> framebuffer_;
  gpu::DeviceHandle<VkDescriptorSetLayout> set_layout_;
  gpu::DeviceHandle<VkPipelineLayout> pipeline_layout_;
  gpu::DeviceHandle<VkPipeline> pipelines_[2];  // [double_sided]: back faces culled, drawn
  gpu::DescriptorSet descriptors_;
};

}  // namespace isd::render
