// Shader modules, descriptor layouts/sets and compute pipelines: the pieces every pass repeats,
// written once. Graphics pipelines are specific to their pass and built there.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace isd::gpu {

DeviceHandle<VkShaderModule> createShaderModule(Context& context, std::span<const uint32_t> spirv);

DeviceHandle<VkDescriptorSetLayout> createDescriptorSetLayout(
    Context& context, std::span<const VkDescriptorSetLayoutBinding> bindings);

DeviceHandle<VkPipelineLayout> createPipelineLayout(Context& context, VkDescriptorSetLayout set_layout,
                                                    uint32_t push_constant_bytes, VkShaderStageFlags push_stages);

DeviceHandle<VkPipeline> createComputePipeline(Context& context, VkShaderModule module, VkPipelineLayout layout,
                                               const VkSpecializationInfo* specialization = nullptr);

// A pool sized exactly for one set of `bindings`, and that set.
class DescriptorSet {
 public:
  DescriptorSet() = default;
  DescriptorSet(Context& context, VkDescriptorSetLayout layout, std::span<const VkDescriptorSetLayoutBinding> bindings);

  VkDescriptorSet get() const { return set_; }
  void writeBuffer(uint32_t binding, VkDescriptorType type, VkBuffer buffer, VkDeviceSize size);
  void writeImage(uint32_t binding, VkDescriptorType type, VkImageView view, VkImageLayout layout,
                  VkSampler sampler = VK_NULL_HANDLE, uint32_t array_element = 0);
  void writeTexelBuffer(uint32_t binding, VkDescriptorType type, VkBufferView view);

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  DeviceHandle<VkDescriptorPool> pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace isd::gpu
