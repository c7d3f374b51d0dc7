// The screen-space curvature buffer and per-pixel anisotropic Gaussian (shaders/curvature.comp).
// Outputs, all RGBA32F in GENERAL layout:
//   kernelAxis():  xyz = the kernel centre (box mean of r), w = sigma_major (radians)
//   kernelMajor(): xyz = major axis t (unit, orthogonal to r), w = sigma_minor (radians)
//   normalDx(), normalDy(): xyz = dn/dx, dn/dy per pixel, w = 1 when that difference was usable
//   reflectionDx(), reflectionDy(): xyz = dr/dx, dr/dy (for the cube map's textureGrad)
// The kernel frame is R = [t, r x t, r] (canonical kernel: centre +z, major axis +x).
// It runs over the mirror-pixel list only; kernelAxis() is cleared first, so xyz = 0 marks every
// other pixel (the other images are undefined there). With a 2x G-buffer the kernel is the moment
// match of the four half-pixel kernels inside each pixel. Given an adaptive path table it also sorts
// the pixels into the path lists (shared::kFirstPathList + path).
#pragma once

#include "gpu/buffer.h"
#include "gpu/image.h"
#include "render/compute_pass.h"
#include "render/gbuffer_pass.h"
#include "render/pixel_lists.h"
#include "sh/adaptive_paths.h"

namespace isd::render {

class CurvaturePass {
 public:
  // `fine_gbuffer`: a G-buffer at twice the size for the 2x footprint, or null for the 1x one.
  // `half_pixel_kernels`: with it, also keep the four half-pixel kernels per pixel (the residual
  // pass integrates over them; 12 RGBA32F values per frame pixel).
  CurvaturePass(gpu::Context& context, const GbufferPass& gbuffer, const GbufferPass* fine_gbuffer,
                const gpu::Buffer& uniforms, uint32_t width, uint32_t height, const PixelLists& lists,
                const sh::AdaptivePathTable* paths, bool half_pixel_kernels);

  void record(VkCommandBuffer cmd) const;

  const gpu::Image& kernelAxis() const { return kernel_axis_; }
  const gpu::Image& kernelMajor() const { return kernel_major_; }
  const gpu::Image& normalDx() const { return normal_dx_; }
  const gpu::Image& normalDy() const { return normal_dy_; }
  const gpu::Image& reflectionDx() const { return reflection_dx_; }
  const gpu::Image& reflectionDy() const { return reflection_dy_; }
  // With the 2x G-buffer and half_pixel_kernels, per fine pixel: its half-pixel kernel centre
  // (w = 1 on the frame pixel's surface, else 0) and its dr/dx, dr/dy per fine pixel; else null.
  const gpu::Image* fineCentre() const { return fine_ ? &fine_centre_ : nullptr; }
  const gpu::Image* fineDx() const { return fine_ ? &fine_dx_ : nullptr; }
  const gpu::Image* fineDy() const { return fine_ ? &fine_dy_ : nullptr; }

 private:
  const PixelLists& lists_;
  shared::CurvaturePush push_{};
  gpu::Buffer paths_;
  gpu::Image kernel_axis_, kernel_major_, normal_dx_, normal_dy_, reflection_dx_, reflection_dy_;
  bool fine_ = false;
  gpu::Image fine_centre_, fine_dx_, fine_dy_;
  ComputePass pass_;
};

}  // namespace isd::render
