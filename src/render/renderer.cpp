#include "render/renderer.h"

#include <chrono>
#include <string>

#include "core/error.h"

namespace isd::render {

void checkResolution(const gpu::Context& context, int width, int height) {
  constexpr int kMaxResolution = 16384;
  if (width <= 0 || height <= 0)
    throw Error(ExitCode::kUsage, "width and height must be positive (got " + std::to_string(width) + "x" +
                                      std::to_string(height) + ")");
  if (width > kMaxResolution || height > kMaxResolution)
    throw Error(ExitCode::kUsage, "resolution " + std::to_string(width) + "x" + std::to_string(height) +
                                      " exceeds the limit of " + std::to_string(kMaxResolution));
  const auto& limits = context.properties().limits;
  uint32_t max_width = std::min(limits.maxFramebufferWidth, limits.maxImageDimension2D);
  uint32_t max_height = std::min(limits.maxFramebufferHeight, limits.maxImageDimension2D);
  if (static_cast<uint32_t>(width) > max_width || static_cast<uint32_t>(height) > max_height)
    throw Error(ExitCode::kDeviceLimit, "resolution " + std::to_string(width) + "x" + std::to_string(height) +
                                            " exceeds the device limit of " + std::to_string(max_width) + "x" +
                                            std::to_string(max_height));
}

Renderer::Renderer(gpu::Context& context, const scene::Scene& scene, const ImageRGB& envmap,
                   const RenderSettings& settings)
    : context_(context), settings_(settings) {
  checkResolution(context, settings.width, settings.height);
  const uint32_t width = static_cast<uint32_t>(settings.width);
  const uint32_t height = static_cast<uint32_t>(settings.height);
  scene_ = uploadScene(context, scene);
  envmap_ = uploadEnvmap(context, envmap);
  output_ = gpu::Image(context, width, height, VK_FORMAT_R32G32B32A32_SFLOAT,
                       VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  context.submitAndWait([&](VkCommandBuffer cmd) {
    gpu::transitionImage(cmd, output_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                         VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_ACCESS_SHADER_WRITE_BIT);
  });
  gbuffer_ = std::make_unique<GbufferPass>(context, scene_, width, height);
  shade_ = std::make_unique<ShadePass>(context, *gbuffer_, envmap_, output_);
}

ImageRGB Renderer::render(const CameraFrame& camera, FrameTimings* timings) {
  shared::GbufferPush push{};
  push.view_projection = camera.view_projection;
  push.jitter_ndc = glm::vec4(0.0f);

  shared::ShadeUniforms uniforms{};
  uniforms.eye = glm::vec4(camera.eye, 1.0f);
  uniforms.forward = glm::vec4(camera.forward, 0.0f);
  uniforms.right_scaled = glm::vec4(camera.right_scaled, 0.0f);
  uniforms.up_scaled = glm::vec4(camera.up_scaled, 0.0f);
  uniforms.jitter_pixels = glm::vec4(0.0f);
  uniforms.size_mode = glm::ivec4(settings_.width, settings_.height, settings_.mirror_mode, 0);
  for (int i = 0; i < 9; ++i) uniforms.irradiance_sh[i] = glm::vec4(settings_.irradiance_sh[i], 0.0f);
  shade_->setUniforms(uniforms);

  FrameTimings local;
  local.gbuffer_ms = context_.submitAndWait([&](VkCommandBuffer cmd) { gbuffer_->record(cmd, push); });
  local.shade_ms = context_.submitAndWait([&](VkCommandBuffer cmd) {
    // The previous frame's read-back of the output must finish before this frame overwrites it.
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier,
                         0, nullptr, 0, nullptr);
    shade_->record(cmd);
  });

  auto start = std::chrono::steady_clock::now();
  std::vector<float> rgba = gpu::downloadRgba32f(context_, output_, VK_IMAGE_LAYOUT_GENERAL);
  ImageRGB image(settings_.width, settings_.height);
  for (size_t i = 0, n = static_cast<size_t>(settings_.width) * settings_.height; i < n; ++i)
    for (int c = 0; c < 3; ++c) image.texels[3 * i + c] = rgba[4 * i + c];
  local.readback_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (timings) *timings = local;
  context_.checkValidation("rendering");
  return image;
}

}  // namespace isd::render
