// FXAA after the fixed tonemap (shaders/tonemap.comp then shaders/fxaa.comp): FXAA works on
// display-encoded colour with perceptual luma, so the linear output is tonemapped first; the
// result is display-encoded (read back and mapped to linear by inverseTonemap for EXR output).
#pragma once

#include "gpu/image.h"
#include "render/compute_pass.h"

namespace isd::render {

class FxaaPass {
 public:
  FxaaPass(gpu::Context& context, const gpu::Image& linear_input, float exposure);

  void record(VkCommandBuffer cmd, int preset) const;
  const gpu::Image& output() const { return output_; }

 private:
  uint32_t width_, height_;
  float exposure_;
  gpu::Image display_, output_;
  gpu::DeviceHandle<VkSampler> sampler_;
  ComputePass tonemap_, fxaa_;
};

// The exact inverse of core/tonemap.h's display transform, for FXAA'd display values.
float inverseTonemapChannel(float display, float exposure);

}  // namespace isd::render
