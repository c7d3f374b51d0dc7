// The window's surface and swapchain. Images are only ever written by a transfer (the viewer copies
// its tonemapped frame in), so no image views or render passes exist. Acquire waits on a fence,
// not a semaphore: the viewer's frame is CPU-paced (lavapipe), and a host wait keeps the one
// queue's submissions in a simple order. Out-of-date and suboptimal swapchains are reported to the
// caller, which recreates; a zero-sized window (minimised) has no swapchain until it grows.
#pragma once

#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace isd::view {

class Swapchain {
 public:
  // Takes ownership of `surface` (destroyed before the context's instance, which must outlive this).
  Swapchain(gpu::Context& context, VkSurfaceKHR surface);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // (Re)creates the swapchain for a framebuffer of width x height; returns false when the surface
  // has no area (minimised), in which case nothing may be acquired.
  bool recreate(int width, int height);
  bool valid() const { return swapchain_ != VK_NULL_HANDLE; }
  VkExtent2D extent() const { return extent_; }
  // Byte order of the 8-bit images: true for B,G,R,A (the usual X11 format), false for R,G,B,A.
  bool bgra() const { return bgra_; }

  // The index of an image ready to be written, or nullopt when the swapchain is out of date.
  std::optional<uint32_t> acquire();
  VkImage image(uint32_t index) const { return images_[index]; }
  // Returns false when the swapchain should be recreated (out of date or suboptimal).
  bool present(uint32_t index);

 private:
  void destroySwapchain(VkSwapchainKHR swapchain);

  gpu::Context& context_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  gpu::DeviceHandle<VkFence> acquire_fence_;
  std::vector<VkImage> images_;
  VkExtent2D extent_{0, 0};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  bool bgra_ = true;
};

}  // namespace isd::view
