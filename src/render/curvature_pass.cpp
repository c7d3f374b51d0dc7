#include "render/curvature_pass.h"

#include <array>

#include "shaders/curvature_comp.spv.h"
#include "shared.h"

namespace isd::render {

CurvaturePass::CurvaturePass(gpu::Context& context, const GbufferPass& gbuffer, const gpu::Buffer& uniforms,
                             uint32_t width, uint32_t height)
    : width_(width), height_(height) {
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  const VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
  kernel_axis_ = gpu::Image(context, width, height, format, usage);
  kernel_major_ = gpu::Image(context, width, height, format, usage);
  normal_dx_ = gpu::Image(context, width, height, format, usage);
  normal_dy_ = gpu::Image(context, width, height, format, usage);
  reflection_dx_ = gpu::Image(context, width, height, format, usage);
  reflection_dy_ = gpu::Image(context, width, height, format, usage);
  gpu::makeGeneral(context, {&kernel_axis_, &kernel_major_, &normal_dx_, &normal_dy_, &reflection_dx_, &reflection_dy_});

  const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  const std::array<VkDescriptorSetLayoutBinding, 10> bindings{{
      computeBinding(shared::kBindingCurvatureUniforms, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER),
      computeBinding(shared::kBindingCurvaturePosition, storage),
      computeBinding(shared::kBindingCurvatureNormal, storage),
      computeBinding(shared::kBindingCurvatureAlbedo, storage),
      computeBinding(shared::kBindingKernelAxis, storage),
      computeBinding(shared::kBindingKernelMajor, storage),
      computeBinding(shared::kBindingNormalDx, storage),
      computeBinding(shared::kBindingNormalDy, storage),
      computeBinding(shared::kBindingReflectionDx, storage),
      computeBinding(shared::kBindingReflectionDy, storage),
  }};
  pass_ = ComputePass(context, kSpirv_curvature_comp, bindings, 0);
  gpu::DescriptorSet& set = pass_.descriptors();
  const VkImageLayout general = VK_IMAGE_LAYOUT_GENERAL;
  set.writeBuffer(shared::kBindingCurvatureUniforms, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms.get(),
                  uniforms.size());
  set.writeImage(shared::kBindingCurvaturePosition, storage, gbuffer.position().view(), general);
  set.writeImage(shared::kBindingCurvatureNormal, storage, gbuffer.normal().view(), general);
  set.writeImage(shared::kBindingCurvatureAlbedo, storage, gbuffer.albedo().view(), general);
  set.writeImage(shared::kBindingKernelAxis, storage, kernel_axis_.view(), general);
  set.writeImage(shared::kBindingKernelMajor, storage, kernel_major_.view(), general);
  set.writeImage(shared::kBindingNormalDx, storage, normal_dx_.view(), general);
  set.writeImage(shared::kBindingNormalDy, storage, normal_dy_.view(), general);
  set.writeImage(shared::kBindingReflectionDx, storage, reflection_dx_.view(), general);
  set.writeImage(shared::kBindingReflectionDy, storage, reflection_dy_.view(), general);
}

void CurvaturePass::record(VkCommandBuffer cmd) const { pass_.record(cmd, {}, width_, height_); }

}  // namespace isd::render
