#include "gpu/pipeline.h"

#include <map>

#include "gpu/vk_check.h"

namespace isd::gpu {

DeviceHandle<VkShaderModule> createShaderModule(Context& context, std::span<const uint32_t> spirv) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(context.device(), &info, nullptr, &module));
  return DeviceHandle<VkShaderModule>(context.device(), module, vkDestroyShaderModule);
}

DeviceHandle<VkDescriptorSetLayout> createDescriptorSetLayout(
    Context& context, std::span<const VkDescriptorSetLayoutBinding> bindings) {
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = static_cast<uint32_t>(bindings.size());
  info.pBindings = bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout));
  return DeviceHandle<VkDescriptorSetLayout>(context.device(), layout, vkDestroyDescriptorSetLayout);
}

DeviceHandle<VkPipelineLayout> createPipelineLayout(Context& context, VkDescriptorSetLayout set_layout,
                                                    uint32_t push_constant_bytes, VkShaderStageFlags push_stages) {
  VkPushConstantRange range{push_stages, 0, push_constant_bytes};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = 1;
  info.pSetLayouts = &set_layout;
  info.pushConstantRangeCount = push_constant_bytes > 0 ? 1 : 0;
  info.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(context.device(), &info, nullptr, &layout));
  return DeviceHandle<VkPipelineLayout>(context.device(), layout, vkDestroyPipelineLayout);
}

DeviceHandle<VkPipeline> createComputePipeline(Context& context, VkShaderModule module, VkPipelineLayout layout,
                                               const VkSpecializationInfo* specialization) {
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = specialization;
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  return DeviceHandle<VkPipeline>(context.device(), pipeline, vkDestroyPipeline);
}

DescriptorSet::DescriptorSet(Context& context, VkDescriptorSetLayout layout,
                             std::span<const VkDescriptorSetLayoutBinding> bindings)
    : device_(context.device()) {
  std::map<VkDescriptorType, uint32_t> counts;
  for (const auto& binding : bindings) counts[binding.descriptorType] += binding.descriptorCount;
  std::vector<VkDescriptorPoolSize> sizes;
  for (auto [type, count] : counts) sizes.push_back({type, count});
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = static_cast<uint32_t>(sizes.size());
  pool_info.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool));
  pool_ = DeviceHandle<VkDescriptorPool>(device_, pool, vkDestroyDescriptorPool);

  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layout;
  VK_CHECK(vkAllocateDescriptorSets(device_, &alloc, &set_));
}

namespace {

// One descriptor of `set` at (binding, array_element); the caller points it at its info.
VkWriteDescriptorSet descriptorWrite(VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                                     uint32_t array_element = 0) {
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.dstArrayElement = array_element;
  write.descriptorCount = 1;
  write.descriptorType = type;
  return write;
}

}  // namespace

void DescriptorSet::writeBuffer(uint32_t binding, VkDescriptorType type, VkBuffer buffer, VkDeviceSize size) {
  VkDescriptorBufferInfo info{buffer, 0, size};
  VkWriteDescriptorSet write = descriptorWrite(set_, binding, type);
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void DescriptorSet::writeImage(uint32_t binding, VkDescriptorType type, VkImageView view, VkImageLayout layout,
                               VkSampler sampler, uint32_t array_element) {
  VkDescriptorImageInfo info{sampler, view, layout};
  VkWriteDescriptorSet write = descriptorWrite(set_, binding, type, array_element);
  write.pImageInfo = &info;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void DescriptorSet::writeTexelBuffer(uint32_t binding, VkDescriptorType type, VkBufferView view) {
  VkWriteDescriptorSet write = descriptorWrite(set_, binding, type);
  write.pTexelBufferView = &view;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

}  // namespace isd::gpu
