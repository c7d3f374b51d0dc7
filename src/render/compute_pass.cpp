#include "render/compute_pass.h"

#include "core/error.h"
#include "shared.h"

namespace isd::render {

ComputePass::ComputePass(gpu::Context& context, std::span<const uint32_t> spirv,
                         std::span<const VkDescriptorSetLayoutBinding> bindings, uint32_t push_constant_bytes,
                         const VkSpecializationInfo* specialization)
    : push_constant_bytes_(push_constant_bytes) {
  set_layout_ = gpu::createDescriptorSetLayout(context, bindings);
  pipeline_layout_ =
      gpu::createPipelineLayout(context, set_layout_.get(), push_constant_bytes, VK_SHADER_STAGE_COMPUTE_BIT);
  auto module = gpu::createShaderModule(context, spirv);
  pipeline_ = gpu::createComputePipeline(context, module.get(), pipeline_layout_.get(), specialization);
  descriptors_ = gpu::DescriptorSet(context, set_layout_.get(), bindings);
}

void ComputePass::bindAndPush(VkCommandBuffer cmd, std::span<const std::byte> push_bytes) const {
  if (push_bytes.size() != push_constant_bytes_)
    throw Error(ExitCode::kInternal, "compute pass pushed " + std::to_string(push_bytes.size()) + " bytes, expects " +
                                         std::to_string(push_constant_bytes_));
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
  VkDescriptorSet set = descriptors_.get();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout_.get(), 0, 1, &set, 0, nullptr);
  if (!push_bytes.empty())
    vkCmdPushConstants(cmd, pipeline_layout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       static_cast<uint32_t>(push_bytes.size()), push_bytes.data());
}

void ComputePass::record(VkCommandBuffer cmd, std::span<const std::byte> push_bytes, uint32_t width,
                         uint32_t height) const {
  bindAndPush(cmd, push_bytes);
  const uint32_t tile = shared::kTileSize;
  vkCmdDispatch(cmd, (width + tile - 1) / tile, (height + tile - 1) / tile, 1);
}

void ComputePass::recordIndirect(VkCommandBuffer cmd, std::span<const std::byte> push_bytes, VkBuffer args,
                                 VkDeviceSize offset) const {
  bindAndPush(cmd, push_bytes);
  vkCmdDispatchIndirect(cmd, args, offset);
}

void computeToComputeBarrier(VkCommandBuffer cmd) {
  // Also orders an earlier read-back (transfer) before the next pass overwrites its image.
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

}  // namespace isd::render
