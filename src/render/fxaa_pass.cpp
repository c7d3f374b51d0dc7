#include "render/fxaa_pass.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "shaders/fxaa_comp.spv.h"
#include "shaders/tonemap_comp.spv.h"
#include "shared.h"

namespace isd::render {

FxaaPass::FxaaPass(gpu::Context& context, const gpu::Image& linear_input, float exposure)
    : width_(linear_input.width()), height_(linear_input.height()), exposure_(exposure) {
  const VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
  display_ = gpu::Image(context, width_, height_, format, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
  output_ = gpu::Image(context, width_, height_, format, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  gpu::makeGeneral(context, {&display_, &output_});
  sampler_ = gpu::createSampler(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);

  const VkImageLayout general = VK_IMAGE_LAYOUT_GENERAL;
  const std::array<VkDescriptorSetLayoutBinding, 2> tonemap_bindings{{
      computeBinding(shared::kBindingTonemapInput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
      computeBinding(shared::kBindingTonemapOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
  }};
  tonemap_ = ComputePass(context, kSpirv_tonemap_comp, tonemap_bindings, sizeof(shared::TonemapPush));
  tonemap_.descriptors().writeImage(shared::kBindingTonemapInput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                    linear_input.view(), general);
  tonemap_.descriptors().writeImage(shared::kBindingTonemapOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                    display_.view(), general);

  const std::array<VkDescriptorSetLayoutBinding, 2> fxaa_bindings{{
      computeBinding(shared::kBindingFxaaInput, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER),
      computeBinding(shared::kBindingFxaaOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
  }};
  fxaa_ = ComputePass(context, kSpirv_fxaa_comp, fxaa_bindings, sizeof(shared::FxaaPush));
  fxaa_.descriptors().writeImage(shared::kBindingFxaaInput, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                 display_.view(), general, sampler_.get());
  fxaa_.descriptors().writeImage(shared::kBindingFxaaOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, output_.view(),
                                 general);
}

void FxaaPass::record(VkCommandBuffer cmd, int preset) const {
  shared::TonemapPush tonemap_push{glm::vec4(exposure_, 0, 0, 0)};
  tonemap_.record(cmd, std::as_bytes(std::span(&tonemap_push, 1)), width_, height_);
  computeToComputeBarrier(cmd);
  // Preset 12's knobs are FXAA 3.11's defaults; 39 uses the same thresholds with 12 search taps.
  shared::FxaaPush fxaa_push{glm::vec4(0.75f, 0.166f, 0.0833f, 0.0f),
                             glm::ivec4(width_, height_, preset, 0)};
  fxaa_.record(cmd, std::as_bytes(std::span(&fxaa_push, 1)), width_, height_);
}

float inverseTonemapChannel(float display, float exposure) {
  float encoded = std::clamp(display, 0.0f, 1.0f);
  float linear01 = encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
  linear01 = std::min(linear01, 1.0f - 1e-7f);
  return -std::log1p(-linear01) / exposure;
}

}  // namespace isd::render
