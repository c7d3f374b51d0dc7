#include "render/envmap_texture.h"

#include <vector>

namespace isd::render {

EnvmapTexture uploadEnvmap(gpu::Context& context, const ImageRGB& envmap) {
  std::vector<float> rgba(static_cast<size_t>(envmap.width) * envmap.height * 4);
  for (size_t i = 0, n = static_cast<size_t>(envmap.width) * envmap.height; i < n; ++i) {
    for (int c = 0; c < 3; ++c) rgba[4 * i + c] = envmap.texels[3 * i + c];
    rgba[4 * i + 3] = 1.0f;
  }
  EnvmapTexture texture;
  texture.image = gpu::Image(context, envmap.width, envmap.height, VK_FORMAT_R32G32B32A32_SFLOAT,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  gpu::uploadImage(context, texture.image, rgba.data(), rgba.size() * sizeof(float));
  texture.sampler = gpu::createSampler(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT,
                                       VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  return texture;
}

}  // namespace isd::render
