#include "view/swapchain.h"

#include <algorithm>

#include "core/error.h"
#include "gpu/vk_check.h"

namespace isd::view {
namespace {

// 8-bit formats the tonemapped sRGB bytes can be copied into unchanged: the copy does no
// conversion, and the presentation engine reads the bytes as sRGB-encoded in either variant.
bool isEightBitColour(VkFormat format) {
  return format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB ||
         format == VK_FORMAT_R8G8B8A8_UNORM || format == VK_FORMAT_R8G8B8A8_SRGB;
}

constexpr uint64_t kAcquireTimeoutNs = 10ull * 1000 * 1000 * 1000;

}  // namespace

Swapchain::Swapchain(gpu::Context& context, VkSurfaceKHR surface) : context_(context), surface_(surface) {
  VkBool32 supported = VK_FALSE;
  VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(context.physicalDevice(), context.queueFamily(), surface, &supported));
  if (!supported) {
    vkDestroySurfaceKHR(context.instance(), surface, nullptr);
    throw Error(ExitCode::kNoDevice, context.deviceName() + " cannot present to this window");
  }
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface, &count, formats.data()));
  auto chosen = std::find_if(formats.begin(), formats.end(), [](const VkSurfaceFormatKHR& f) {
    return isEightBitColour(f.format) && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  });
  if (chosen == formats.end()) {
    vkDestroySurfaceKHR(context.instance(), surface, nullptr);
    throw Error(ExitCode::kNoDevice, "the window offers no 8-bit sRGB swapchain format");
  }
  format_ = chosen->format;
  bgra_ = format_ == VK_FORMAT_B8G8R8A8_UNORM || format_ == VK_FORMAT_B8G8R8A8_SRGB;
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(context.device(), &fence_info, nullptr, &fence));
  acquire_fence_ = gpu::DeviceHandle<VkFence>(context.device(), fence, vkDestroyFence);
}

Swapchain::~Swapchain() {
  vkDeviceWaitIdle(context_.device());
  destroySwapchain(swapchain_);
  vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
}

void Swapchain::destroySwapchain(VkSwapchainKHR swapchain) {
  if (swapchain) vkDestroySwapchainKHR(context_.device(), swapchain, nullptr);
}

bool Swapchain::recreate(int width, int height) {
  VK_CHECK(vkDeviceWaitIdle(context_.device()));
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physicalDevice(), surface_, &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {  // the surface takes the swapchain's size: use the framebuffer's
    extent.width = std::clamp(static_cast<uint32_t>(std::max(width, 0)), caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(static_cast<uint32_t>(std::max(height, 0)), caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0 || width <= 0 || height <= 0) {
    destroySwapchain(std::exchange(swapchain_, VK_NULL_HANDLE));
    images_.clear();
    extent_ = {0, 0};
    return false;
  }
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
    throw Error(ExitCode::kNoDevice, "the window's swapchain images cannot be written by a copy");

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = caps.maxImageCount == 0 ? caps.minImageCount + 1 : std::min(caps.minImageCount + 1, caps.maxImageCount);
  info.imageFormat = format_;
  info.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : static_cast<VkCompositeAlphaFlagBitsKHR>(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &created));
  destroySwapchain(std::exchange(swapchain_, created));

  uint32_t count = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, nullptr));
  images_.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, images_.data()));
  extent_ = extent;
  return true;
}

std::optional<uint32_t> Swapchain::acquire() {
  uint32_t index = 0;
  VkFence fence = acquire_fence_.get();
  VkResult result = vkAcquireNextImageKHR(context_.device(), swapchain_, kAcquireTimeoutNs, VK_NULL_HANDLE, fence, &index);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) return std::nullopt;
  if (result == VK_TIMEOUT || result == VK_NOT_READY)
    throw Error(ExitCode::kVulkan, "the window system gave no swapchain image within 10 s");
  if (result != VK_SUBOPTIMAL_KHR) VK_CHECK(result);  // suboptimal still delivers an image
  VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, kAcquireTimeoutNs));
  VK_CHECK(vkResetFences(context_.device(), 1, &fence));
  return index;
}

bool Swapchain::present(uint32_t index) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain_;
  info.pImageIndices = &index;
  // No wait semaphore: the copy into the image was waited for on the host (gpu::Context::submitAndWait).
  VkResult result = vkQueuePresentKHR(context_.queue(), &info);
  if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return false;
  VK_CHECK(result);
  return true;
}

}  // namespace isd::view
