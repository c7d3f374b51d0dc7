#include "render/shade_pass.h"

#include <array>
#include <cstring>

#include "shaders/shade_comp.spv.h"

namespace isd::render {

ShadePass::ShadePass(gpu::Context& context, const GbufferPass& gbuffer, const EnvmapTexture& envmap,
                     const gpu::Image& output)
    : width_(output.width()), height_(output.height()) {
  uniforms_ = gpu::Buffer(context, sizeof(shared::ShadeUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                          gpu::Buffer::Memory::kHostVisible);
  const VkShaderStageFlags stage = VK_SHADER_STAGE_COMPUTE_BIT;
  const std::array<VkDescriptorSetLayoutBinding, 6> bindings{{
      {shared::kBindingShadeUniforms, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stage, nullptr},
      {shared::kBindingGbufferPosition, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, stage, nullptr},
      {shared::kBindingGbufferNormal, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, stage, nullptr},
      {shared::kBindingGbufferAlbedo, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, stage, nullptr},
      {shared::kBindingEnvmap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stage, nullptr},
      {shared::kBindingShadeOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, stage, nullptr},
  }};
  set_layout_ = gpu::createDescriptorSetLayout(context, bindings);
  pipeline_layout_ = gpu::createPipelineLayout(context, set_layout_.get(), 0, 0);
  auto module = gpu::createShaderModule(context, kSpirv_shade_comp);
  pipeline_ = gpu::createComputePipeline(context, module.get(), pipeline_layout_.get());

  descriptors_ = gpu::DescriptorSet(context, set_layout_.get(), bindings);
  descriptors_.writeBuffer(shared::kBindingShadeUniforms, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms_.get(),
                           uniforms_.size());
  const VkImageLayout general = VK_IMAGE_LAYOUT_GENERAL;
  descriptors_.writeImage(shared::kBindingGbufferPosition, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gbuffer.position().view(),
                          general);
  descriptors_.writeImage(shared::kBindingGbufferNormal, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gbuffer.normal().view(),
                          general);
  descriptors_.writeImage(shared::kBindingGbufferAlbedo, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gbuffer.albedo().view(),
                          general);
  descriptors_.writeImage(shared::kBindingEnvmap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, envmap.image.view(),
                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, envmap.sampler.get());
  descriptors_.writeImage(shared::kBindingShadeOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, output.view(), general);
}

void ShadePass::setUniforms(const shared::ShadeUniforms& uniforms) {
  std::memcpy(uniforms_.mapped(), &uniforms, sizeof(uniforms));
}

void ShadePass::record(VkCommandBuffer cmd) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
  VkDescriptorSet set = descriptors_.get();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout_.get(), 0, 1, &set, 0, nullptr);
  const uint32_t tile = shared::kTileSize;
  vkCmdDispatch(cmd, (width_ + tile - 1) / tile, (height_ + tile - 1) / tile, 1);
}

}  // namespace isd::render
