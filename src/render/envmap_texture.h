// An equirect envmap as an RGBA32F sampled image with the convention's sampler: bilinear,
// REPEAT in u, CLAMP_TO_EDGE in v, mip 0 only.
#pragma once

#include "core/image.h"
#include "gpu/context.h"
#include "gpu/image.h"

namespace isd::render {

struct EnvmapTexture {
  gpu::Image image;
  gpu::DeviceHandle<VkSampler> sampler;
};

EnvmapTexture uploadEnvmap(gpu::Context& context, const ImageRGB& envmap);

}  // namespace isd::render
