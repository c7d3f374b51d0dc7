#include "render/pixel_lists.h"

#include <cstring>

namespace isd::render {

PixelLists::PixelLists(gpu::Context& context, uint32_t width, uint32_t height) {
  const VkDeviceSize records = recordOffset(shared::kMaxPixelLists);
  const VkDeviceSize pixels = VkDeviceSize(width) * height * shared::kMaxPixelLists * sizeof(uint32_t);
  buffer_ = gpu::Buffer(context, records + pixels,
                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                            VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        gpu::Buffer::Memory::kHostVisible);
}

void PixelLists::recordReset(VkCommandBuffer cmd) const {
  std::array<uint32_t, 4 * shared::kMaxPixelLists> records{};
  for (int i = 0; i < shared::kMaxPixelLists; ++i) records[4 * i + 1] = records[4 * i + 2] = 1;
  vkCmdUpdateBuffer(cmd, buffer_.get(), 0, sizeof(records), records.data());
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0,
                       nullptr, 0, nullptr);
}

void PixelLists::recordAppendBarrier(VkCommandBuffer cmd) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT |
                           VK_PIPELINE_STAGE_HOST_BIT,
                       0, 1, &barrier, 0, nullptr, 0, nullptr);
}

std::array<uint32_t, shared::kMaxPixelLists> PixelLists::counts() const {
  uint32_t records[4 * shared::kMaxPixelLists];
  std::memcpy(records, buffer_.mapped(), sizeof(records));
  std::array<uint32_t, shared::kMaxPixelLists> counts{};
  for (int i = 0; i < shared::kMaxPixelLists; ++i) counts[i] = records[4 * i + 3];
  return counts;
}

}  // namespace isd::render
