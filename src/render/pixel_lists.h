// The compaction buffer (layout at shared::kMaxPixelLists): lists of pixels that later passes
// dispatch over indirectly, so pixels a pass does not need cost nothing rather than an early
// return. Reset at the start of each frame; the counts are read back after it.
#pragma once

#include <array>
#include <cstdint>

#include "gpu/buffer.h"
#include "shared.h"

namespace isd::render {

class PixelLists {
 public:
  PixelLists(gpu::Context& context, uint32_t width, uint32_t height);

  // Zero every record (workgroups 0, y = z = 1, count 0); a barrier orders it before shaders.
  void recordReset(VkCommandBuffer cmd) const;
  // Shader appends made visible to indirect dispatches and shader reads of later passes.
  static void recordAppendBarrier(VkCommandBuffer cmd);
  // Byte offset of list `index`'s dispatch record (for vkCmdDispatchIndirect).
  static VkDeviceSize recordOffset(int index) { return static_cast<VkDeviceSize>(index) * 16; }
  std::array<uint32_t, shared::kMaxPixelLists> counts() const;  // after the frame's fence

  const gpu::Buffer& buffer() const { return buffer_; }

 private:
  gpu::Buffer buffer_;
};

}  // namespace isd::render
