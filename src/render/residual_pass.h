// The full-frequency hybrid's residual pass (shaders/residual.comp): E - E_L as a mip-mapped
// equirect texture, integrated over each mirror pixel's footprint box and added to the ISD result.
#pragma once

#include <vector>

#include "core/image.h"
#include "gpu/image.h"
#include "render/compute_pass.h"
#include "render/curvature_pass.h"
#include "render/gbuffer_pass.h"
#include "render/residual_detail.h"
#include "shared.h"

namespace isd::render {

// The residual E - E_L at the envmap's texels (E_L evaluated exactly at each texel centre).
ImageRGB residualImage(const ImageRGB& envmap, const sh::ShCoefficientsRGB& band_limited);

// RGBA mip levels of an equirect image, level k of max(1, W >> k) x max(1, H >> k) texels, each
// the 2x2 box average of the level above (edge texels repeated where a size is odd).
std::vector<std::vector<float>> equirectMipChain(const ImageRGB& image);

// detail_thresholds (render/residual_detail.h): where the pass may space its taps by a coarse
// mip level, and where it must space them closer than a texel.
class ResidualPass {
 public:
  ResidualPass(gpu::Context& context, const GbufferPass& gbuffer, const CurvaturePass& curvature,
               const gpu::Image& output, const ImageRGB& residual,
               const ResidualDetailThresholds& detail_thresholds);
  void record(VkCommandBuffer cmd) const;

 private:
  uint32_t width_, height_;
  shared::ResidualPush push_{};
  gpu::Image map_;
  gpu::DeviceHandle<VkSampler> sampler_;
  ComputePass pass_;
};

}  // namespace isd::render
