// Puts one tonemapped frame on screen: the 8-bit RGB bytes are packed into a host-visible staging
// buffer in the swapchain's byte order and copied into the acquired image, which is left in
// PRESENT_SRC. The staging buffer follows the frame size.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/buffer.h"
#include "gpu/context.h"

namespace isd::view {

class FrameUpload {
 public:
  explicit FrameUpload(gpu::Context& context) : context_(context) {}

  // `rgb` is width x height x 3 bytes, row 0 at the top; returns the milliseconds of the copy.
  double copyToImage(VkImage image, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgb, bool bgra);

 private:
  gpu::Context& context_;
  gpu::Buffer staging_;
};

}  // namespace isd::view
