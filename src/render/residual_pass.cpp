#include "render/residual_pass.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "render/residual_detail.h"
#include "shaders/residual_comp.spv.h"
#include "sh/adaptive_paths.h"
#include "sh/sh_projection.h"

namespace isd::render {

static_assert(shared::kAdaptivePathDelta == sh::kPathDelta && shared::kAdaptivePathCubature == sh::kPathCubature,
              "the residual shader reads the adaptive path codes");

ImageRGB residualImage(const ImageRGB& envmap, const sh::ShCoefficientsRGB& band_limited) {
  // Same texel centres as the projection's (docs/conventions.md), so E_L is exact at each texel.
  ImageRGB residual = sh::reconstructEquirect(band_limited, envmap.width, envmap.height);
  for (size_t i = 0; i < residual.texels.size(); ++i) residual.texels[i] = envmap.texels[i] - residual.texels[i];
  return residual;
}

std::vector<std::vector<float>> equirectMipChain(const ImageRGB& image) {
  std::vector<std::vector<float>> levels;
  int w = image.width, h = image.height;
  std::vector<float> level(static_cast<size_t>(w) * h * 4);
  for (size_t i = 0, n = static_cast<size_t>(w) * h; i < n; ++i) {
    for (int c = 0; c < 3; ++c) level[4 * i + c] = image.texels[3 * i + c];
    level[4 * i + 3] = 1.0f;
  }
  levels.push_back(level);
  while (w > 1 || h > 1) {
    const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
    const std::vector<float>& above = levels.back();
    std::vector<float> next(static_cast<size_t>(nw) * nh * 4);
    for (int y = 0; y < nh; ++y)
      for (int x = 0; x < nw; ++x)
        for (int c = 0; c < 4; ++c) {
          auto at = [&](int i, int j) {
            return above[(static_cast<size_t>(std::min(j, h - 1)) * w + std::min(i, w - 1)) * 4 + c];
          };
          next[(static_cast<size_t>(y) * nw + x) * 4 + c] =
              0.25f * (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1));
        }
    levels.push_back(std::move(next));
    w = nw, h = nh;
  }
  return levels;
}

ResidualMap makeResidualMap(const ImageRGB& residual, const ImageRGB& envmap, const ResidualDetailThresholds& thresholds) {
  if (envmap.width != residual.width || envmap.height != residual.height)
    throw Error(ExitCode::kInternal, "the residual and its envmap differ in size");
  ResidualMap map{residual.width, residual.height, equirectMipChain(residual), equirectMipChain(envmap)};
  const std::vector<std::vector<int8_t>> detail = residualDetailLevels(map.levels, map.width, map.height, thresholds);
  for (size_t j = 0; j < map.levels.size(); ++j)
    for (size_t i = 0; i < detail[j].size(); ++i)
      map.levels[j][4 * i + 3] = map.envmap_levels[j][4 * i + 3] = static_cast<float>(detail[j][i]);
  return map;
}

ResidualPass::ResidualPass(gpu::Context& context, const GbufferPass& gbuffer, const CurvaturePass& curvature,
                           const gpu::Image& output, const PixelLists& lists, const ResidualMap& residual,
                           bool small_footprints_take_envmap, bool exact_taps_only)
    : width_(output.width()), height_(output.height()), lists_(lists) {
  const std::vector<std::vector<float>>& levels = residual.levels;
  // Layer 0 is E - E_L, layer 1 is E (uploadMipChain takes each mip's layers one after another).
  map_ = gpu::Image(context, static_cast<uint32_t>(residual.width), static_cast<uint32_t>(residual.height),
                    VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                    static_cast<uint32_t>(levels.size()), gpu::Image::Kind::kPair);
  if (residual.envmap_levels.size() != levels.size()) throw Error(ExitCode::kInternal, "the residual map has no E layer");
  std::vector<std::vector<float>> layers = levels;
  for (size_t j = 0; j < layers.size(); ++j)
    layers[j].insert(layers[j].end(), residual.envmap_levels[j].begin(), residual.envmap_levels[j].end());
  gpu::uploadMipChain(context, map_, layers);
  // Each tap reads the one mip level nearest its prefilter width, not a blend of two: half the
  // texel reads. On the benchmark scenes the residual pass ran 19-43 % faster (teapot at 1x: no
  // change), interior RMSE moved by -5 to +1.3 % and mean FLIP by at most 0.0001 (docs/method.md
  // "Full frequency").
  sampler_ = gpu::createSampler(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT,
                                VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 1.0f, static_cast<float>(levels.size() - 1),
                                VK_SAMPLER_MIPMAP_MODE_NEAREST);
  push_.map = glm::vec4(static_cast<float>(M_PI) / static_cast<float>(residual.height),
                        static_cast<float>(levels.size() - 1), static_cast<float>(residual.width),
                        static_cast<float>(residual.height));

  const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  push_.footprint = glm::ivec4(curvature.fineCentre() ? 2 : 1, exact_taps_only ? 1 : 0, static_cast<int>(width_),
                               static_cast<int>(height_));
  push_.paths = glm::ivec4(small_footprints_take_envmap ? 1 : 0, 0, 0, 0);

  const std::array<VkDescriptorSetLayoutBinding, 10> bindings{{
      computeBinding(shared::kBindingResidualReflection, storage),
      computeBinding(shared::kBindingResidualDx, storage),
      computeBinding(shared::kBindingResidualDy, storage),
      computeBinding(shared::kBindingResidualAlbedo, storage),
      computeBinding(shared::kBindingResidualMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER),
      computeBinding(shared::kBindingResidualOutput, storage),
      computeBinding(shared::kBindingResidualFineCentre, storage),
      computeBinding(shared::kBindingResidualFineDx, storage),
      computeBinding(shared::kBindingResidualFineDy, storage),
      computeBinding(shared::kBindingResidualLists, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
  }};
  // Two pipelines of one shader (shaders/residual.comp, kExactTaps): the series one, the exact one.
  const VkSpecializationMapEntry entry{0, 0, sizeof(VkBool32)};
  for (VkBool32 exact = VK_FALSE; exact <= VK_TRUE; ++exact) {
    const VkSpecializationInfo specialization{1, &entry, sizeof(exact), &exact};
    ComputePass& pass = stages_[exact];
    pass = ComputePass(context, kSpirv_residual_comp, bindings, sizeof(shared::ResidualPush), &specialization);
    gpu::DescriptorSet& set = pass.descriptors();
    const VkImageLayout general = VK_IMAGE_LAYOUT_GENERAL;
    set.writeImage(shared::kBindingResidualReflection, storage, curvature.kernelAxis().view(), general);
    set.writeImage(shared::kBindingResidualDx, storage, curvature.reflectionDx().view(), general);
    set.writeImage(shared::kBindingResidualDy, storage, curvature.reflectionDy().view(), general);
    set.writeImage(shared::kBindingResidualAlbedo, storage, gbuffer.albedo().view(), general);
    set.writeImage(shared::kBindingResidualMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, map_.view(),
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, sampler_.get());
    set.writeImage(shared::kBindingResidualOutput, storage, output.view(), general);
    set.writeBuffer(shared::kBindingResidualLists, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lists.buffer().get(),
                    lists.buffer().size());
    // At 1x the shader reads no half-pixel kernels; the frame's dr/dx image stands in for them.
    const gpu::Image& stand_in = curvature.reflectionDx();
    set.writeImage(shared::kBindingResidualFineCentre, storage, (curvature.fineCentre() ? *curvature.fineCentre() : stand_in).view(), general);
    set.writeImage(shared::kBindingResidualFineDx, storage, (curvature.fineDx() ? *curvature.fineDx() : stand_in).view(), general);
    set.writeImage(shared::kBindingResidualFineDy, storage, (curvature.fineDy() ? *curvature.fineDy() : stand_in).view(), general);
  }
}

void ResidualPass::record(VkCommandBuffer cmd) const {
  // Over the mirror list, not the frame: on lavapipe an early return does not make a pixel free.
  // A frame-sized dispatch whose invocations all returned at once still took 40-50 ms on the
  // Suzanne scene (4 ms over the list), and the pass took 20-38 % longer on the benchmark scenes
  // (images bit-identical; docs/method.md "Full frequency").
  // The exact pipeline reads the list the series one appended to.
  const auto push = std::as_bytes(std::span(&push_, 1));
  const int lists[2] = {shared::kMirrorList, shared::kResidualExactList};
  for (size_t stage = 0; stage < stages_.size(); ++stage) {
    if (stage > 0) PixelLists::recordAppendBarrier(cmd);
    stages_[stage].recordIndirect(cmd, push, lists_.buffer().get(), PixelLists::recordOffset(lists[stage]));
  }
}

}  // namespace isd::render
