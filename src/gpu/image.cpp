#include "gpu/image.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/error.h"
#include "gpu/buffer.h"
#include "gpu/vk_check.h"

namespace isd::gpu {
namespace {

bool isDepthFormat(VkFormat format) {
  return format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D24_UNORM_S8_UINT || format == VK_FORMAT_D16_UNORM;
}

}  // namespace

Image::Image(Context& context, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
             uint32_t mip_levels, Kind kind)
    : format_(format), width_(width), height_(height), mip_levels_(mip_levels), layers_(kind == Kind::kCube ? 6 : kind == Kind::kPair ? 2 : 1) {
  VkDevice device = context.device();
  const auto& limits = context.properties().limits;
  if (width == 0 || height == 0 || width > limits.maxImageDimension2D || height > limits.maxImageDimension2D)
    throw Error(ExitCode::kDeviceLimit, "image of " + std::to_string(width) + "x" + std::to_string(height) +
                                            " is outside the device limit of " +
                                            std::to_string(limits.maxImageDimension2D));
  aspect_ = isDepthFormat(format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = mip_levels;
  info.arrayLayers = layers_;
  if (kind == Kind::kCube) info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImage(device, &info, nullptr, &image));
  image_ = DeviceHandle<VkImage>(device, image, vkDestroyImage);

  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(device, image, &requirements);
  memory_ = context.allocateMemory(requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, "an image");
  VkDeviceMemory memory = memory_.get();
  VK_CHECK(vkBindImageMemory(device, image, memory, 0));

  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = image;
  view_info.viewType = kind == Kind::kCube   ? VK_IMAGE_VIEW_TYPE_CUBE
                      : kind == Kind::kPair ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                            : VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = format;
  view_info.subresourceRange = {aspect_, 0, mip_levels, 0, layers_};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(device, &view_info, nullptr, &view));
  view_ = DeviceHandle<VkImageView>(device, view, vkDestroyImageView);
}

void transitionImage(VkCommandBuffer cmd, const Image& image, VkImageLayout from, VkImageLayout to,
                     VkPipelineStageFlags src_stage, VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                     VkAccessFlags dst_access) {
  transitionImage(cmd, image.get(), {image.aspect(), 0, image.mipLevels(), 0, image.layers()}, from, to, src_stage,
                  src_access, dst_stage, dst_access);
}

void transitionImage(VkCommandBuffer cmd, VkImage image, const VkImageSubresourceRange& range, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                     VkPipelineStageFlags dst_stage, VkAccessFlags dst_access) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = src_access;
  barrier.dstAccessMask = dst_access;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = range;
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

void makeGeneral(Context& context, std::initializer_list<const Image*> images) {
  context.submitAndWait([&](VkCommandBuffer cmd) {
    for (const Image* image : images)
      transitionImage(cmd, *image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                      0, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT);
  });
}

namespace {

// The one upload path: `levels[mip]` = (bytes, size) of that mip's layers, tightly packed; the
// image ends in SHADER_READ_ONLY_OPTIMAL for the fragment and compute stages.
void uploadLevels(Context& context, const Image& image, const std::vector<std::pair<const void*, size_t>>& levels) {
  size_t total = 0;
  for (const auto& level : levels) total += level.second;
  Buffer staging(context, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, Buffer::Memory::kHostVisible);
  std::vector<VkBufferImageCopy> regions;
  size_t offset = 0;
  for (uint32_t mip = 0; mip < levels.size(); ++mip) {
    std::memcpy(static_cast<char*>(staging.mapped()) + offset, levels[mip].first, levels[mip].second);
    VkBufferImageCopy region{};
    region.bufferOffset = offset;
    region.imageSubresource = {image.aspect(), mip, 0, image.layers()};
    region.imageExtent = {std::max(1u, image.width() >> mip), std::max(1u, image.height() >> mip), 1};
    regions.push_back(region);
    offset += levels[mip].second;
  }
  context.submitAndWait([&](VkCommandBuffer cmd) {
    transitionImage(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                    VK_ACCESS_TRANSFER_WRITE_BIT);
    vkCmdCopyBufferToImage(cmd, staging.get(), image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           static_cast<uint32_t>(regions.size()), regions.data());
    transitionImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                    VK_ACCESS_SHADER_READ_BIT);
  });
}

}  // namespace

void uploadImage(Context& context, const Image& image, const void* texels, size_t bytes) {
  uploadLevels(context, image, {{texels, bytes}});
}

void uploadMipChain(Context& context, const Image& image, const std::vector<std::vector<float>>& levels) {
  std::vector<std::pair<const void*, size_t>> views;
  for (const auto& level : levels) views.emplace_back(level.data(), level.size() * sizeof(float));
  uploadLevels(context, image, views);
}

std::vector<float> downloadRgba32f(Context& context, const Image& image, VkImageLayout layout) {
  if (image.format() != VK_FORMAT_R32G32B32A32_SFLOAT)
    throw Error(ExitCode::kInternal, "downloadRgba32f needs an RGBA32F image");
  size_t bytes = static_cast<size_t>(image.width()) * image.height() * 4 * sizeof(float);
  Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, Buffer::Memory::kHostVisible);
  context.submitAndWait([&](VkCommandBuffer cmd) {
    transitionImage(cmd, image, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                    VK_ACCESS_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {image.aspect(), 0, 0, 1};
    region.imageExtent = {image.width(), image.height(), 1};
    vkCmdCopyImageToBuffer(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.get(), 1, &region);
    transitionImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout, VK_PIPELINE_STAGE_TRANSFER_BIT,
                    VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                    VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT);
    VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                         nullptr, 0, nullptr);
  });
  std::vector<float> texels(bytes / sizeof(float));
  std::memcpy(texels.data(), staging.mapped(), bytes);
  return texels;
}

DeviceHandle<VkSampler> createSampler(Context& context, VkFilter filter, VkSamplerAddressMode address_u,
                                      VkSamplerAddressMode address_v, float max_anisotropy, float max_lod,
                                      VkSamplerMipmapMode mipmap_mode) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = filter;
  info.minFilter = filter;
  info.mipmapMode = mipmap_mode;
  info.addressModeU = address_u;
  info.addressModeV = address_v;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.anisotropyEnable = max_anisotropy > 1.0f && context.enabledFeatures().samplerAnisotropy;
  info.maxAnisotropy = info.anisotropyEnable ? max_anisotropy : 1.0f;
  info.minLod = 0.0f;
  info.maxLod = max_lod;
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
  return DeviceHandle<VkSampler>(context.device(), sampler, vkDestroySampler);
}

}  // namespace isd::gpu
