// A VkBuffer with its own memory. Host-visible buffers stay mapped for their lifetime; device-local
// buffers are filled through a staging copy (createWithData picks whichever the device offers).
#pragma once

#include <cstddef>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace isd::gpu {

class Buffer {
 public:
  enum class Memory { kHostVisible, kDeviceLocal };

  Buffer() = default;
  Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, Memory memory);

  // A device-local buffer (host-visible where the device has such memory, as lavapipe and
  // resizable-BAR GPUs do) holding `data`.
  static Buffer createWithData(Context& context, const void* data, VkDeviceSize size, VkBufferUsageFlags usage);

  VkBuffer get() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }  // null unless host visible

 private:
  DeviceHandle<VkBuffer> buffer_;
  DeviceHandle<VkDeviceMemory> memory_;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

// A view of `buffer` as `format` texels, for a VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER binding (the
// buffer needs VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT). Throws isd::Error(kDeviceLimit) when the
// buffer holds more texels than the device's maxTexelBufferElements.
DeviceHandle<VkBufferView> createTexelBufferView(Context& context, const Buffer& buffer, VkFormat format,
                                                 VkDeviceSize texel_bytes, const char* what);

}  // namespace isd::gpu
