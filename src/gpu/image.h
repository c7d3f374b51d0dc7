// A 2D VkImage with its memory and a default view, plus the few layout/copy helpers the passes use.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace isd::gpu {

class Image {
 public:
  Image() = default;
  // A cube has 6 square layers (+X, -X, +Y, -Y, +Z, -Z); a pair is a 2D array of two layers.
  enum class Kind { k2D, kCube, kPair };

  Image(Context& context, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
        uint32_t mip_levels = 1, Kind kind = Kind::k2D);

  VkImage get() const { return image_.get(); }
  VkImageView view() const { return view_.get(); }
  VkFormat format() const { return format_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  uint32_t mipLevels() const { return mip_levels_; }
  uint32_t layers() const { return layers_; }
  VkImageAspectFlags aspect() const { return aspect_; }

 private:
  DeviceHandle<VkImage> image_;
  DeviceHandle<VkDeviceMemory> memory_;
  DeviceHandle<VkImageView> view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  uint32_t width_ = 0, height_ = 0, mip_levels_ = 1, layers_ = 1;
  VkImageAspectFlags aspect_ = VK_IMAGE_ASPECT_COLOR_BIT;
};

// A full-image layout transition with an execution and memory dependency.
void transitionImage(VkCommandBuffer cmd, const Image& image, VkImageLayout from, VkImageLayout to,
                     VkPipelineStageFlags src_stage, VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                     VkAccessFlags dst_access);
// The same for an image this layer does not own (a swapchain image), over `range`.
void transitionImage(VkCommandBuffer cmd, VkImage image, const VkImageSubresourceRange& range, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                     VkPipelineStageFlags dst_stage, VkAccessFlags dst_access);

// Puts freshly created images into GENERAL layout, where the compute passes read and write them.
void makeGeneral(Context& context, std::initializer_list<const Image*> images);

// Uploads tightly packed texels of mip 0 and leaves the image in SHADER_READ_ONLY_OPTIMAL.
void uploadImage(Context& context, const Image& image, const void* texels, size_t bytes);

// Uploads every mip of every layer of an RGBA32F image: `levels[mip]` holds that mip's layers one
// after another, tightly packed. Leaves the image in SHADER_READ_ONLY_OPTIMAL.
void uploadMipChain(Context& context, const Image& image, const std::vector<std::vector<float>>& levels);

// Reads back mip 0 of an RGBA32F image that is in `layout` (the image is returned to `layout`).
std::vector<float> downloadRgba32f(Context& context, const Image& image, VkImageLayout layout);

// A sampler owned by the device (mip levels blended linearly unless `mipmap_mode` says otherwise).
DeviceHandle<VkSampler> createSampler(Context& context, VkFilter filter, VkSamplerAddressMode address_u,
                                      VkSamplerAddressMode address_v, float max_anisotropy = 1.0f,
                                      float max_lod = 0.0f,
                                      VkSamplerMipmapMode mipmap_mode = VK_SAMPLER_MIPMAP_MODE_LINEAR);

}  // namespace isd::gpu
