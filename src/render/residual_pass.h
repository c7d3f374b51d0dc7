// The full-frequency hybrid's residual pass (shaders/residual.comp): E - E_L as a mip-mapped
// equirect texture, integrated over each mirror pixel's footprint box and added to the ISD result.
#pragma once

#include <array>
#include <vector>

#include "core/image.h"
#include "gpu/image.h"
#include "render/compute_pass.h"
#include "render/curvature_pass.h"
#include "render/gbuffer_pass.h"
#include "render/pixel_lists.h"
#include "render/residual_detail.h"
#include "shared.h"

namespace isd::render {

// The residual E - E_L at the envmap's texels (E_L evaluated exactly at each texel centre).
ImageRGB residualImage(const ImageRGB& envmap, const sh::ShCoefficientsRGB& band_limited);

// RGBA mip levels of an equirect image, level k of max(1, W >> k) x max(1, H >> k) texels, each
// the 2x2 box average of the level above (edge texels repeated where a size is odd).
std::vector<std::vector<float>> equirectMipChain(const ImageRGB& image);

// What the residual pass samples, made once per envmap and degree (not per frame size): the mip
// chain of E - E_L with the detail levels (render/residual_detail.h) in its alpha channel, which
// no tap reads, and the mip chain of E itself with the same alpha. Footprints on the adaptive
// delta and cubature paths take E through the taps (shaders/residual.comp), so the E_L detail
// that E adds, smooth at those footprints' size, does not change their tap spacing.
struct ResidualMap {
  int width = 0, height = 0;  // level 0
  std::vector<std::vector<float>> levels;         // E - E_L
  std::vector<std::vector<float>> envmap_levels;  // E
};
ResidualMap makeResidualMap(const ImageRGB& residual, const ImageRGB& envmap, const ResidualDetailThresholds& thresholds);

class ResidualPass {
 public:
  ResidualPass(gpu::Context& context, const GbufferPass& gbuffer, const CurvaturePass& curvature,
               const gpu::Image& output, const PixelLists& lists, const ResidualMap& residual,
               bool small_footprints_take_envmap, bool exact_taps_only = false);
  void record(VkCommandBuffer cmd) const;

 private:
  uint32_t width_, height_;
  const PixelLists& lists_;
  shared::ResidualPush push_{};
  gpu::Image map_;
  gpu::DeviceHandle<VkSampler> sampler_;
  // The two pipelines of shaders/residual.comp (kExactTaps): taps placed by the series, over the
  // mirror list, appending what it cannot place to the exact one's list.
  std::array<ComputePass, 2> stages_;
};

}  // namespace isd::render
