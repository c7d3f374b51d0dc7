#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>

#include "core/error.h"
#include "render/interior_mask.h"
#include "render/memory_estimate.h"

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
  checkRendererFitsDevice(context, scene, envmap, settings);  // before any allocation
  const uint32_t width = static_cast<uint32_t>(settings.width);
  const uint32_t height = static_cast<uint32_t>(settings.height);
  scene_ = uploadScene(context, scene);
  envmap_ = uploadEnvmap(context, envmap);
  output_ = gpu::Image(context, width, height, VK_FORMAT_R32G32B32A32_SFLOAT,
                       VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  gpu::makeGeneral(context, {&output_});
  uniforms_ = gpu::Buffer(context, sizeof(shared::ShadeUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                          gpu::Buffer::Memory::kHostVisible);
  gbuffer_ = std::make_unique<GbufferPass>(context, scene_, width, height);
  timestamps_ = std::make_unique<gpu::TimestampQueries>(context, kMaxSsaa * kMaxSsaa);
  lists_ = std::make_unique<PixelLists>(context, width, height);
  shade_ = std::make_unique<ShadePass>(context, *gbuffer_, uniforms_, envmap_, output_, *lists_);
  if (settings.fxaa) fxaa_ = std::make_unique<FxaaPass>(context, output_, settings.exposure);
  const sh::AdaptivePathTable* paths =
      settings.isd && settings.adaptive_paths ? &*settings.adaptive_paths : nullptr;
  if (settings.footprint_scale != 1 && settings.footprint_scale != 2)
    throw Error(ExitCode::kUsage, "the footprint scale must be 1 or 2 (got " + std::to_string(settings.footprint_scale) + ")");
  has_mirrors_ = sceneHasMirrors(scene, settings.mirror_mode);
  // A scene without mirror surfaces has nothing to filter: no curvature, ISD or cube-map pipeline.
  if (!has_mirrors_) return;
  if ((settings.isd || settings.cubemap) && settings.footprint_scale == 2) {
    checkResolution(context, 2 * settings.width, 2 * settings.height);
    fine_gbuffer_ = std::make_unique<GbufferPass>(context, scene_, 2 * width, 2 * height);
  }
  if (settings.isd || settings.cubemap)
    curvature_ = std::make_unique<CurvaturePass>(context, *gbuffer_, fine_gbuffer_.get(), uniforms_, width, height,
                                                 *lists_, paths, settings.isd && settings.residual);
  if (settings.cubemap) cubemap_ = std::make_unique<CubemapPass>(context, *gbuffer_, *curvature_, output_, *lists_, *settings.cubemap);
  if (settings.isd) createIsdPasses(context, *settings.isd, paths);
  if (settings.isd && settings.residual)
    residual_ = std::make_unique<ResidualPass>(context, *gbuffer_, *curvature_, output_, *lists_, *settings.residual,
                                               paths != nullptr, settings.residual_exact_taps);
}

void Renderer::createIsdPasses(gpu::Context& context, const IsdSetup& full, const sh::AdaptivePathTable* paths) {
  auto make = [&](const IsdSetup& setup, int mode, int list) {
    return std::make_unique<IsdPass>(context, *gbuffer_, *curvature_, output_, setup.table, setup.env, setup.variant,
                                     setup.shader_cache_dir, *lists_, mode, list);
  };
  if (!paths) {
    isd_ = make(full, shared::kIsdModePlain, shared::kMirrorList);
    return;
  }
  // Only the paths the table can choose get a pipeline.
  std::vector<bool> used(shared::kMaxPixelLists, false);
  for (uint32_t path : paths->path) used[path] = true;
  for (uint32_t path = 0; path < used.size(); ++path) {
    if (!used[path]) continue;
    const int list = shared::kFirstPathList + static_cast<int>(path);
    if (path == sh::kPathDelta || path == sh::kPathCubature) {
      // In the full-frequency hybrid these small footprints take E itself through the residual
      // pass's taps, the box the reference filters with (docs/method.md "Full frequency").
      if (!settings_.residual)
        path_passes_.push_back({path, make(full, path == sh::kPathDelta ? shared::kIsdModeDelta : shared::kIsdModeCubature, list)});
      continue;
    }
    const size_t bucket = path - sh::kPathIsdBase;
    const bool top = bucket + 1 == paths->bucket_degrees.size();
    const IsdSetup* setup = top ? &full : nullptr;
    if (!top && bucket < settings_.isd_buckets.size() && settings_.isd_buckets[bucket]) setup = &*settings_.isd_buckets[bucket];
    if (!setup || setup->table.lmax != paths->bucket_degrees[bucket])
      throw Error(ExitCode::kInternal, "adaptive ISD: no setup of degree " + std::to_string(paths->bucket_degrees[bucket]));
    path_passes_.push_back({path, make(*setup, shared::kIsdModeTable, list)});
  }
}

double Renderer::isdShaderGenerationMs() const {
  double ms = isd_ ? isd_->shaderGenerationMs() : 0.0;
  for (const PathPass& p : path_passes_) ms += p.pass->shaderGenerationMs();
  return ms;
}

bool Renderer::isdShaderFromCache() const {
  bool cached = !isd_ || isd_->shaderFromCache();
  for (const PathPass& p : path_passes_) cached = cached && p.pass->shaderFromCache();
  return cached;
}

bool sceneHasMirrors(const scene::Scene& scene, int mirror_mode) {
  return !scene.indices.empty() &&
         (mirror_mode == shared::kMirrorAll ||
          std::any_of(scene.materials.begin(), scene.materials.end(),
                      [](const scene::Material& m) { return m.metallic >= 0.5f; }));
}

glm::vec2 ssaaOffset(int i, int j, int n) {
  return glm::vec2((i + 0.5f) / n - 0.5f, (j + 0.5f) / n - 0.5f);
}

void Renderer::recordGbuffer(VkCommandBuffer cmd, const GbufferPass& pass, const shared::GbufferPush& push,
                             uint32_t sample) const {
  timestamps_->recordBegin(cmd, sample);
  pass.record(cmd, push);
  timestamps_->recordEnd(cmd, sample);
}

void Renderer::recordSample(VkCommandBuffer cmd, const CameraFrame& camera, glm::vec2 offset, float weight,
                            bool accumulate, uint32_t sample) const {
  shared::GbufferPush gbuffer_push{};
  gbuffer_push.view_projection = camera.view_projection;
  // A pixel offset d moves NDC by 2d/size (NDC y points down like pixel rows).
  gbuffer_push.jitter_ndc = glm::vec4(2.0f * offset.x / settings_.width, 2.0f * offset.y / settings_.height, 0, 0);
  recordGbuffer(cmd, *gbuffer_, gbuffer_push, sample);

  // The output's previous writers (an earlier sample, an earlier frame's read-back) come first.
  VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  before.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT;
  before.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &before, 0, nullptr, 0, nullptr);
  shared::ShadePush shade_push{};
  shade_push.jitter_pixels = glm::vec4(offset, 0.0f, 0.0f);
  shade_push.accumulate = glm::vec4(weight, accumulate ? 1.0f : 0.0f, 0.0f, 0.0f);
  shade_->record(cmd, shade_push);
}

void Renderer::writeUniforms(const CameraFrame& camera) {
  last_eye_ = camera.eye;
  shared::ShadeUniforms uniforms{};
  uniforms.eye = glm::vec4(camera.eye, 1.0f);
  uniforms.forward = glm::vec4(camera.forward, 0.0f);
  uniforms.right_scaled = glm::vec4(camera.right_scaled, 0.0f);
  uniforms.up_scaled = glm::vec4(camera.up_scaled, 0.0f);
  uniforms.size_mode = glm::ivec4(settings_.width, settings_.height, settings_.mirror_mode, 0);
  for (int i = 0; i < 9; ++i) uniforms.irradiance_sh[i] = glm::vec4(settings_.irradiance_sh[i], 0.0f);
  std::memcpy(uniforms_.mapped(), &uniforms, sizeof(uniforms));
}

ImageRGB Renderer::render(const CameraFrame& camera, const FrameRequest& request, FrameTimings* timings) {
  writeUniforms(camera);
  FrameTimings local;
  if (request.method == Method::kSsaa) {
    const int n = request.ssaa;
    if (n < 1 || n > kMaxSsaa)
      throw Error(ExitCode::kUsage, "--ssaa must be in 1.." + std::to_string(kMaxSsaa) + " (got " + std::to_string(n) + ")");
    const float weight = 1.0f / static_cast<float>(n * n);
    local.frame_ms = context_.submitAndWait([&](VkCommandBuffer cmd) {
      timestamps_->recordReset(cmd);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          recordSample(cmd, camera, ssaaOffset(i, j, n), weight, i + j > 0, static_cast<uint32_t>(j * n + i));
    });
    local.gbuffer_timestamp_ms = timestamps_->sumMs(static_cast<uint32_t>(n * n));
  } else {
    const bool filtered = has_mirrors_ && (request.method == Method::kIsd || request.method == Method::kCubemap);
    // (In the full-frequency hybrid the residual pass alone may serve every mirror pixel: a constant
    // envmap's footprints all take the delta and cubature paths.)
    if (filtered && ((request.method == Method::kIsd && !isd_ && path_passes_.empty() && !residual_) ||
                     (request.method == Method::kCubemap && !cubemap_)))
      throw Error(ExitCode::kInternal, "the renderer was configured without this method");
    shared::GbufferPush push{};
    push.view_projection = camera.view_projection;
    local.gbuffer_ms = context_.submitAndWait([&](VkCommandBuffer cmd) {
      timestamps_->recordReset(cmd);
      recordGbuffer(cmd, *gbuffer_, push, 0);
    });
    local.gbuffer_timestamp_ms = timestamps_->sumMs(1);
    if (fine_gbuffer_ && filtered) {
      local.footprint_gbuffer_ms = context_.submitAndWait([&](VkCommandBuffer cmd) {
        timestamps_->recordReset(cmd);
        recordGbuffer(cmd, *fine_gbuffer_, push, 0);
      });
      local.gbuffer_timestamp_ms += timestamps_->sumMs(1);
    }
    local.shade_ms = context_.submitAndWait([&](VkCommandBuffer cmd) {
      if (filtered) lists_->recordReset(cmd);
      VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
      barrier.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
      barrier.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                           &barrier, 0, nullptr, 0, nullptr);
      shared::ShadePush shade_push{};
      shade_push.accumulate = glm::vec4(1.0f, 0.0f, filtered ? 1.0f : 0.0f, 0.0f);
      shade_->record(cmd, shade_push);
    });
    if (filtered) {
      // Each compute pass is its own submission: lavapipe's compute timestamps are wrong, fences are not.
      local.curvature_ms = context_.submitAndWait([&](VkCommandBuffer cmd) {
        computeToComputeBarrier(cmd);
        PixelLists::recordAppendBarrier(cmd);
        curvature_->record(cmd);
      });
      auto filter = [&](auto record) {
        return context_.submitAndWait([&](VkCommandBuffer cmd) {
          computeToComputeBarrier(cmd);
          PixelLists::recordAppendBarrier(cmd);
          record(cmd);
        });
      };
      if (request.method == Method::kCubemap) {
        local.isd_ms = filter([&](VkCommandBuffer cmd) { cubemap_->record(cmd); });
      } else if (isd_) {
        local.isd_ms = filter([&](VkCommandBuffer cmd) { isd_->record(cmd); });
        local.isd_paths = isd_->pathCounts();
      } else {
        for (const PathPass& p : path_passes_) {
          const double ms = filter([&](VkCommandBuffer cmd) { p.pass->record(cmd); });
          local.path_ms[p.path] = ms;
          local.isd_ms += ms;
          if (p.path >= sh::kPathIsdBase) {
            IsdPathCounts counts = p.pass->pathCounts();
            local.isd_paths.delta += counts.delta;
            local.isd_paths.table += counts.table;
            local.isd_paths.clamped_top += counts.clamped_top;
          }
        }
      }
      if (request.method == Method::kIsd && residual_) {
        local.residual_ms = filter([&](VkCommandBuffer cmd) { residual_->record(cmd); });
        local.isd_ms += local.residual_ms;
      }
      const auto counts = lists_->counts();
      local.mirror_pixels = counts[shared::kMirrorList];
      local.residual_exact_pixels = counts[shared::kResidualExactList];
      for (int path = 0; path + shared::kFirstPathList < shared::kResidualExactList; ++path)
        local.path_pixels[path] = counts[shared::kFirstPathList + path];
    }
    local.frame_ms = local.gbuffer_ms + local.footprint_gbuffer_ms + local.shade_ms + local.curvature_ms + local.isd_ms;
  }
  if (request.fxaa_preset != 0) {
    if (!fxaa_) throw Error(ExitCode::kInternal, "the renderer was configured without FXAA");
    local.fxaa_ms = context_.submitAndWait([&](VkCommandBuffer cmd) {
      computeToComputeBarrier(cmd);
      fxaa_->record(cmd, request.fxaa_preset);
    });
    local.frame_ms += local.fxaa_ms;
  }
  // The hybrid's truth, E filtered by a non-negative footprint, is never negative, but its two
  // parts are filtered by different kernels (a Gaussian for E_L, the box for the residual), so
  // beside a bright light, where E_L rings below zero, their sum can be (PicaPica +
  // studio_small_03: 1,189 pixels, down to -5). Clamped, a value can only come closer to the truth.
  // This is done here rather than in shaders/residual.comp, where the same max() made llvmpipe's
  // residual pass 30-50 % slower on the default scene (interleaved runs, docs/method.md).
  const bool hybrid = request.method == Method::kIsd && residual_ && request.fxaa_preset == 0;
  ImageRGB image = readBack(local, request.fxaa_preset != 0, hybrid);
  if (timings) *timings = local;
  context_.checkValidation("rendering");
  return image;
}

KernelImages Renderer::readKernelImages() {
  if (!curvature_) throw Error(ExitCode::kInternal, "kernel images exist only for the ISD and cube-map methods on scenes with mirrors");
  const int w = settings_.width, h = settings_.height;
  auto fetch = [&](const gpu::Image& image) { return gpu::downloadRgba32f(context_, image, VK_IMAGE_LAYOUT_GENERAL); };
  std::vector<float> axis = fetch(curvature_->kernelAxis()), major = fetch(curvature_->kernelMajor());
  std::vector<float> dndx = fetch(curvature_->normalDx()), dndy = fetch(curvature_->normalDy());
  std::vector<float> position = fetch(gbuffer_->position());
  KernelImages images{ImageRGB(w, h), ImageRGB(w, h), ImageRGB(w, h), ImageRGB(w, h), ImageRGB(w, h), ImageRGB(w, h), {}, {}};
  // The curvature pass writes mirror pixels only; elsewhere the other images are undefined.
  for (size_t i = 0, n = static_cast<size_t>(w) * h; i < n; ++i)
    if (axis[4 * i] == 0.0f && axis[4 * i + 1] == 0.0f && axis[4 * i + 2] == 0.0f)
      for (std::vector<float>* image : {&major, &dndx, &dndy})
        for (int c = 0; c < 4; ++c) (*image)[4 * i + c] = 0.0f;
  std::vector<bool> mirror(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < mirror.size(); ++i) mirror[i] = axis[4 * i] != 0.0f || axis[4 * i + 1] != 0.0f || axis[4 * i + 2] != 0.0f;
  std::vector<float> normal = fetch(gbuffer_->normal());
  InteriorMasks masks = computeInteriorMasks(w, h, position, normal, mirror);
  images.interior_mirror = std::move(masks.continuous);
  images.interior_same_surface = std::move(masks.same_surface);
  for (size_t i = 0, n = static_cast<size_t>(w) * h; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      images.kernel_centre.texels[3 * i + c] = axis[4 * i + c];
      images.major_axis.texels[3 * i + c] = major[4 * i + c];
      images.normal_dx.texels[3 * i + c] = dndx[4 * i + c];
      images.normal_dy.texels[3 * i + c] = dndy[4 * i + c];
    }
    if (mirror[i]) {
      const glm::vec3 p(position[4 * i], position[4 * i + 1], position[4 * i + 2]);
      const glm::vec3 n(normal[4 * i], normal[4 * i + 1], normal[4 * i + 2]);
      const glm::vec3 r = glm::reflect(glm::normalize(p - last_eye_), n);
      for (int c = 0; c < 3; ++c) images.reflected.texels[3 * i + c] = r[c];
    }
    float sigma_major = axis[4 * i + 3], sigma_minor = major[4 * i + 3];
    images.sigmas.texels[3 * i + 0] = sigma_major;
    images.sigmas.texels[3 * i + 1] = sigma_minor;
    images.sigmas.texels[3 * i + 2] = sigma_major > 0.0f ? sigma_minor / sigma_major : 0.0f;
  }
  return images;
}

ImageRGB Renderer::readBack(FrameTimings& timings, bool display_encoded, bool clamp_negative) {
  auto start = std::chrono::steady_clock::now();
  std::vector<float> rgba =
      gpu::downloadRgba32f(context_, display_encoded ? fxaa_->output() : output_, VK_IMAGE_LAYOUT_GENERAL);
  ImageRGB image(settings_.width, settings_.height);
  for (size_t i = 0, n = static_cast<size_t>(settings_.width) * settings_.height; i < n; ++i)
    for (int c = 0; c < 3; ++c)
      image.texels[3 * i + c] =
          display_encoded  ? inverseTonemapChannel(rgba[4 * i + c], settings_.exposure)
          : clamp_negative ? std::max(rgba[4 * i + c], 0.0f)
                           : rgba[4 * i + c];
  timings.readback_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return image;
}

}  // namespace isd::render
