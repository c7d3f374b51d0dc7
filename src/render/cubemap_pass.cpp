#include "render/cubemap_pass.h"

#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "shaders/cubemap_comp.spv.h"
#include "shared.h"

namespace isd::render {

glm::vec3 cubeTexelDirection(int face, int i, int j, int size) {
  // (sc, tc) in [-1, 1], texel centres; Vulkan spec "Cube Map Face Selection" inverted per face.
  const float sc = 2.0f * (i + 0.5f) / size - 1.0f, tc = 2.0f * (j + 0.5f) / size - 1.0f;
  switch (face) {
    case 0: return glm::normalize(glm::vec3(1.0f, -tc, -sc));
    case 1: return glm::normalize(glm::vec3(-1.0f, -tc, sc));
    case 2: return glm::normalize(glm::vec3(sc, 1.0f, tc));
    case 3: return glm::normalize(glm::vec3(sc, -1.0f, -tc));
    case 4: return glm::normalize(glm::vec3(sc, -tc, 1.0f));
    default: return glm::normalize(glm::vec3(-sc, -tc, -1.0f));
  }
}

CubeFaces bakeCube(int size, const std::function<glm::vec3(glm::vec3)>& radiance) {
  if (size < 1 || (size & (size - 1)) != 0) throw Error(ExitCode::kInternal, "cube face size must be a power of two");
  CubeFaces faces;
  faces.size = size;
  std::vector<float> level(static_cast<size_t>(6) * size * size * 4);
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        glm::vec3 value = radiance(cubeTexelDirection(face, i, j, size));
        float* texel = &level[((static_cast<size_t>(face) * size + j) * size + i) * 4];
        texel[0] = value.r, texel[1] = value.g, texel[2] = value.b, texel[3] = 1.0f;
      }
  faces.levels.push_back(std::move(level));
  for (int s = size / 2; s >= 1; s /= 2) {
    const std::vector<float>& above = faces.levels.back();
    std::vector<float> next(static_cast<size_t>(6) * s * s * 4);
    for (int face = 0; face < 6; ++face)
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i)
          for (int c = 0; c < 4; ++c) {
            auto at = [&](int x, int y) { return above[((static_cast<size_t>(face) * 2 * s + y) * 2 * s + x) * 4 + c]; };
            next[((static_cast<size_t>(face) * s + j) * s + i) * 4 + c] =
                0.25f * (at(2 * i, 2 * j) + at(2 * i + 1, 2 * j) + at(2 * i, 2 * j + 1) + at(2 * i + 1, 2 * j + 1));
          }
    faces.levels.push_back(std::move(next));
  }
  return faces;
}

CubemapPass::CubemapPass(gpu::Context& context, const GbufferPass& gbuffer, const CurvaturePass& curvature,
                         const gpu::Image& output, const PixelLists& lists, const CubeFaces& faces)
    : width_(output.width()), height_(output.height()), lists_(lists) {
  push_.size = glm::ivec4(static_cast<int>(width_), static_cast<int>(height_), 0, 0);
  const uint32_t size = static_cast<uint32_t>(faces.size);
  cube_ = gpu::Image(context, size, size, VK_FORMAT_R32G32B32A32_SFLOAT,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                     static_cast<uint32_t>(faces.levels.size()), gpu::Image::Kind::kCube);
  gpu::uploadMipChain(context, cube_, faces.levels);
  // 16x anisotropy where the device supports it, except on llvmpipe: its (Mesa 22.3) anisotropic
  // filtering of cube maps returns wrong texels in a regular pattern (measured here: interior
  // RMSE 0.39 with 4x or 16x against 0.044 with 1x on the default scene), so it samples trilinear.
  anisotropy_ = context.deviceName().find("llvmpipe") != std::string::npos
                    ? 1.0f
                    : std::min(16.0f, context.properties().limits.maxSamplerAnisotropy);
  const float anisotropy = anisotropy_;
  sampler_ = gpu::createSampler(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, anisotropy,
                                static_cast<float>(faces.levels.size() - 1));

  const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  const std::array<VkDescriptorSetLayoutBinding, 7> bindings{{
      computeBinding(shared::kBindingCubeReflection, storage),
      computeBinding(shared::kBindingCubeDx, storage),
      computeBinding(shared::kBindingCubeDy, storage),
      computeBinding(shared::kBindingCubeAlbedo, storage),
      computeBinding(shared::kBindingCubeMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER),
      computeBinding(shared::kBindingCubeOutput, storage),
      computeBinding(shared::kBindingCubeLists, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
  }};
  pass_ = ComputePass(context, kSpirv_cubemap_comp, bindings, sizeof(shared::CubemapPush));
  gpu::DescriptorSet& set = pass_.descriptors();
  const VkImageLayout general = VK_IMAGE_LAYOUT_GENERAL;
  set.writeImage(shared::kBindingCubeReflection, storage, curvature.kernelAxis().view(), general);
  set.writeImage(shared::kBindingCubeDx, storage, curvature.reflectionDx().view(), general);
  set.writeImage(shared::kBindingCubeDy, storage, curvature.reflectionDy().view(), general);
  set.writeImage(shared::kBindingCubeAlbedo, storage, gbuffer.albedo().view(), general);
  set.writeImage(shared::kBindingCubeMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, cube_.view(),
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, sampler_.get());
  set.writeImage(shared::kBindingCubeOutput, storage, output.view(), general);
  set.writeBuffer(shared::kBindingCubeLists, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lists.buffer().get(), lists.buffer().size());
}

void CubemapPass::record(VkCommandBuffer cmd) const {
  // Over the mirror list, as the residual pass (residual_pass.cpp says why): 2-3.5 ms less on
  // the Suzanne and teapot scenes, the same on the default scene, whose mirrors fill the frame.
  pass_.recordIndirect(cmd, std::as_bytes(std::span(&push_, 1)), lists_.buffer().get(),
                       PixelLists::recordOffset(shared::kMirrorList));
}

}  // namespace isd::render
