#include "render/curvature_pass.h"

#include <array>
#include <string>
#include <vector>

#include "core/error.h"

#include "shaders/curvature_comp.spv.h"
#include "shared.h"

namespace isd::render {

CurvaturePass::CurvaturePass(gpu::Context& context, const GbufferPass& gbuffer, const GbufferPass* fine_gbuffer,
                             const gpu::Buffer& uniforms, uint32_t width, uint32_t height, const PixelLists& lists,
                             const sh::AdaptivePathTable* paths, bool half_pixel_kernels)
    : lists_(lists) {
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  const VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
  kernel_axis_ = gpu::Image(context, width, height, format, usage | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  kernel_major_ = gpu::Image(context, width, height, format, usage);
  normal_dx_ = gpu::Image(context, width, height, format, usage);
  normal_dy_ = gpu::Image(context, width, height, format, usage);
  reflection_dx_ = gpu::Image(context, width, height, format, usage);
  reflection_dy_ = gpu::Image(context, width, height, format, usage);
  gpu::makeGeneral(context, {&kernel_axis_, &kernel_major_, &normal_dx_, &normal_dy_, &reflection_dx_, &reflection_dy_});
  fine_ = fine_gbuffer != nullptr && half_pixel_kernels;
  if (fine_) {
    for (gpu::Image* image : {&fine_centre_, &fine_dx_, &fine_dy_})
      *image = gpu::Image(context, 2 * width, 2 * height, format, usage);
    gpu::makeGeneral(context, {&fine_centre_, &fine_dx_, &fine_dy_});
  }

  const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  std::vector<uint32_t> path_of_cell{0};
  if (paths) {
    for (uint32_t path : paths->path)
      if (shared::kFirstPathList + path >= static_cast<uint32_t>(shared::kResidualExactList))
        throw Error(ExitCode::kInternal, "adaptive path " + std::to_string(path) + " has no pixel list");
    path_of_cell = paths->path;
    push_.paths = glm::ivec4(1, paths->params.sigma_count, paths->params.aspect_count, 0);
    push_.path_grid = glm::vec4(paths->logSigmaMin(), paths->logSigmaStep(), 0.0f, 0.0f);
  }
  push_.paths.w = fine_gbuffer ? 2 : 1;
  push_.outputs.x = fine_ ? 1 : 0;
  paths_ = gpu::Buffer::createWithData(context, path_of_cell.data(), path_of_cell.size() * sizeof(uint32_t),
                                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

  const std::array<VkDescriptorSetLayoutBinding, 17> bindings{{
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
      computeBinding(shared::kBindingCurvatureLists, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
      computeBinding(shared::kBindingCurvaturePaths, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
      computeBinding(shared::kBindingCurvatureFinePosition, storage),
      computeBinding(shared::kBindingCurvatureFineNormal, storage),
      computeBinding(shared::kBindingCurvatureFineCentre, storage),
      computeBinding(shared::kBindingCurvatureFineDx, storage),
      computeBinding(shared::kBindingCurvatureFineDy, storage),
  }};
  pass_ = ComputePass(context, kSpirv_curvature_comp, bindings, sizeof(shared::CurvaturePush));
  gpu::DescriptorSet& set = pass_.descriptors();
  const VkImageLayout general = VK_IMAGE_LAYOUT_GENERAL;
  set.writeBuffer(shared::kBindingCurvatureUniforms, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms.get(),
                  uniforms.size());
  set.writeImage(shared::kBindingCurvaturePosition, storage, gbuffer.position().view(), general);
  set.writeImage(shared::kBindingCurvatureNormal, storage, gbuffer.normal().view(), general);
  set.writeImage(shared::kBindingCurvatureAlbedo, storage, gbuffer.albedo().view(), general);
  const GbufferPass& fine = fine_gbuffer ? *fine_gbuffer : gbuffer;
  set.writeImage(shared::kBindingCurvatureFinePosition, storage, fine.position().view(), general);
  set.writeImage(shared::kBindingCurvatureFineNormal, storage, fine.normal().view(), general);
  // Without half-pixel kernels the shader never touches their images; the frame's stand in.
  set.writeImage(shared::kBindingCurvatureFineCentre, storage, (fine_ ? fine_centre_ : reflection_dx_).view(), general);
  set.writeImage(shared::kBindingCurvatureFineDx, storage, (fine_ ? fine_dx_ : reflection_dx_).view(), general);
  set.writeImage(shared::kBindingCurvatureFineDy, storage, (fine_ ? fine_dy_ : reflection_dx_).view(), general);
  set.writeImage(shared::kBindingKernelAxis, storage, kernel_axis_.view(), general);
  set.writeImage(shared::kBindingKernelMajor, storage, kernel_major_.view(), general);
  set.writeImage(shared::kBindingNormalDx, storage, normal_dx_.view(), general);
  set.writeImage(shared::kBindingNormalDy, storage, normal_dy_.view(), general);
  set.writeImage(shared::kBindingReflectionDx, storage, reflection_dx_.view(), general);
  set.writeImage(shared::kBindingReflectionDy, storage, reflection_dy_.view(), general);
  set.writeBuffer(shared::kBindingCurvatureLists, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lists.buffer().get(),
                  lists.buffer().size());
  set.writeBuffer(shared::kBindingCurvaturePaths, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, paths_.get(), paths_.size());
}

void CurvaturePass::record(VkCommandBuffer cmd) const {
  const VkClearColorValue zero{};
  VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(cmd, kernel_axis_.get(), VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &range);
  VkMemoryBarrier cleared{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  cleared.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  cleared.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &cleared, 0,
                       nullptr, 0, nullptr);
  pass_.recordIndirect(cmd, std::as_bytes(std::span(&push_, 1)), lists_.buffer().get(),
                       PixelLists::recordOffset(shared::kMirrorList));
}

}  // namespace isd::render
