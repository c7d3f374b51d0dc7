#include "render/shade_pass.h"

#include <array>

#include "shaders/shade_comp.spv.h"

namespace isd::render {

ShadePass::ShadePass(gpu::Context& context, const GbufferPass& gbuffer, const gpu::Buffer& uniforms,
                     const EnvmapTexture& envmap, const gpu::Image& output, const PixelLists& lists)
    : width_(output.width()), height_(output.height()) {
  const std::array<VkDescriptorSetLayoutBinding, 7> bindings{{
      computeBinding(shared::kBindingShadeUniforms, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER),
      computeBinding(shared::kBindingGbufferPosition, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
      computeBinding(shared::kBindingGbufferNormal, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
      computeBinding(shared::kBindingGbufferAlbedo, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
      computeBinding(shared::kBindingEnvmap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER),
      computeBinding(shared::kBindingShadeOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
      computeBinding(shared::kBindingShadeLists, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
  }};
  pass_ = ComputePass(context, kSpirv_shade_comp, bindings, sizeof(shared::ShadePush));
  gpu::DescriptorSet& set = pass_.descriptors();
  const VkImageLayout general = VK_IMAGE_LAYOUT_GENERAL;
  set.writeBuffer(shared::kBindingShadeUniforms, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms.get(), uniforms.size());
  set.writeImage(shared::kBindingGbufferPosition, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gbuffer.position().view(), general);
  set.writeImage(shared::kBindingGbufferNormal, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gbuffer.normal().view(), general);
  set.writeImage(shared::kBindingGbufferAlbedo, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gbuffer.albedo().view(), general);
  set.writeImage(shared::kBindingEnvmap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, envmap.image.view(),
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, envmap.sampler.get());
  set.writeImage(shared::kBindingShadeOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, output.view(), general);
  set.writeBuffer(shared::kBindingShadeLists, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lists.buffer().get(),
                  lists.buffer().size());
}

void ShadePass::record(VkCommandBuffer cmd, const shared::ShadePush& push) const {
  pass_.record(cmd, std::as_bytes(std::span(&push, 1)), width_, height_);
}

}  // namespace isd::render
