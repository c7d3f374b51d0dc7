#include "gpu/buffer.h"

#include <cstring>
#include <string>

#include "core/error.h"

#include "gpu/vk_check.h"

namespace isd::gpu {

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, Memory memory) : size_(size) {
  VkDevice device = context.device();
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
  buffer_ = DeviceHandle<VkBuffer>(device, buffer, vkDestroyBuffer);

  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device, buffer, &requirements);
  const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  memory_ = memory == Memory::kHostVisible
                ? context.allocateMemory(requirements, host, VK_MEMORY_PROPERTY_HOST_CACHED_BIT, "a host-visible buffer")
                : context.allocateMemory(requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, "a device buffer");
  VkDeviceMemory device_memory = memory_.get();
  VK_CHECK(vkBindBufferMemory(device, buffer, device_memory, 0));
  if (memory == Memory::kHostVisible) VK_CHECK(vkMapMemory(device, device_memory, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

Buffer Buffer::createWithData(Context& context, const void* data, VkDeviceSize size, VkBufferUsageFlags usage) {
  const VkMemoryPropertyFlags direct = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                       VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  bool unified = context.findMemoryType(~0u, direct) != UINT32_MAX && context.isCpuDevice();
  if (unified) {
    Buffer buffer(context, size, usage, Memory::kHostVisible);
    std::memcpy(buffer.mapped(), data, size);
    return buffer;
  }
  Buffer staging(context, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, Memory::kHostVisible);
  std::memcpy(staging.mapped(), data, size);
  Buffer buffer(context, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, Memory::kDeviceLocal);
  context.submitAndWait([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, staging.get(), buffer.get(), 1, &region);
  });
  return buffer;
}

DeviceHandle<VkBufferView> createTexelBufferView(Context& context, const Buffer& buffer, VkFormat format,
                                                 VkDeviceSize texel_bytes, const char* what) {
  const VkDeviceSize texels = buffer.size() / texel_bytes;
  const uint32_t limit = context.properties().limits.maxTexelBufferElements;
  if (texels > limit)
    throw Error(ExitCode::kDeviceLimit, std::string(what) + " needs " + std::to_string(texels) +
                                       " texels in a texel buffer; this device allows " + std::to_string(limit));
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = buffer.get();
  info.format = format;
  info.offset = 0;
  info.range = texels * texel_bytes;
  VkBufferView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBufferView(context.device(), &info, nullptr, &view));
  return DeviceHandle<VkBufferView>(context.device(), view, vkDestroyBufferView);
}

}  // namespace isd::gpu
