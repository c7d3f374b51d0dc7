// A compute pass: one pipeline, one descriptor set, dispatched over the image in kTileSize x
// kTileSize workgroups or indirectly over a pixel list. The passes (shading, curvature, ISD) differ only in their
// shader and bindings, so this is written once.
#pragma once

#include <span>

#include "gpu/context.h"
#include "gpu/pipeline.h"

namespace isd::render {

class ComputePass {
 public:
  ComputePass() = default;
  ComputePass(gpu::Context& context, std::span<const uint32_t> spirv,
              std::span<const VkDescriptorSetLayoutBinding> bindings, uint32_t push_constant_bytes,
              const VkSpecializationInfo* specialization = nullptr);

  gpu::DescriptorSet& descriptors() { return descriptors_; }
  // Binds, pushes `push_bytes` (may be empty) and dispatches over width x height pixels.
  void record(VkCommandBuffer cmd, std::span<const std::byte> push_bytes, uint32_t width, uint32_t height) const;
  // Binds, pushes and dispatches the workgroup count a shader wrote at `offset` of `args`.
  void recordIndirect(VkCommandBuffer cmd, std::span<const std::byte> push_bytes, VkBuffer args,
                      VkDeviceSize offset) const;

 private:
  void bindAndPush(VkCommandBuffer cmd, std::span<const std::byte> push_bytes) const;

  gpu::DeviceHandle<VkDescriptorSetLayout> set_layout_;
  gpu::DeviceHandle<VkPipelineLayout> pipeline_layout_;
  gpu::DeviceHandle<VkPipeline> pipeline_;
  gpu::DescriptorSet descriptors_;
  uint32_t push_constant_bytes_ = 0;
};

// Every binding of a compute pass has the same shape: one descriptor, compute stage.
constexpr VkDescriptorSetLayoutBinding computeBinding(int binding, VkDescriptorType type) {
  return {static_cast<uint32_t>(binding), type, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
}

// A barrier between two compute passes: earlier shader writes visible to later shader reads/writes
// (and earlier transfers done before later writes).
void computeToComputeBarrier(VkCommandBuffer cmd);

}  // namespace isd::render
