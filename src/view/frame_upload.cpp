#include "view/frame_upload.h"

#include "core/error.h"
#include "gpu/image.h"

namespace isd::view {
namespace {

constexpr VkImageSubresourceRange kColour{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};

}  // namespace

double FrameUpload::copyToImage(VkImage image, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgb,
                                bool bgra) {
  const size_t pixels = static_cast<size_t>(width) * height;
  if (rgb.size() != pixels * 3) throw Error(ExitCode::kInternal, "frame bytes do not match the swapchain size");
  if (staging_.size() != pixels * 4)
    staging_ = gpu::Buffer(context_, pixels * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::Buffer::Memory::kHostVisible);
  auto* out = static_cast<uint8_t*>(staging_.mapped());
  const int red = bgra ? 2 : 0, blue = bgra ? 0 : 2;
  for (size_t i = 0; i < pixels; ++i) {
    out[4 * i + red] = rgb[3 * i];
    out[4 * i + 1] = rgb[3 * i + 1];
    out[4 * i + blue] = rgb[3 * i + 2];
    out[4 * i + 3] = 255;
  }
  return context_.submitAndWait([&](VkCommandBuffer cmd) {
    // UNDEFINED: the previous contents are overwritten whole, so they need not be kept.
    gpu::transitionImage(cmd, image, kColour, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyBufferToImage(cmd, staging_.get(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    // Presentation needs no access mask: the host waits for this submission before presenting.
    gpu::transitionImage(cmd, image, kColour, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0);
  });
}

}  // namespace isd::view
