#include "view/view_renderer.h"

#include <chrono>
#include <cstdio>

#include "render/isd_shader_source.h"

namespace isd::view {

ViewRenderer::ViewRenderer(gpu::Context& context, const scene::Scene& scene, std::vector<app::EnvmapInput> envmaps,
                           app::PrecomputeOptions choices, int mirror_mode)
    : context_(context), scene_(scene), envmaps_(std::move(envmaps)), choices_(choices), mirror_mode_(mirror_mode) {
  // Every method can be picked at any time, so every method's data is prepared up front.
  choices_.cubemap = true;
  choices_.isd = true;
}

double ViewRenderer::ensure(const RendererKey& key) {
  if (renderer_ && key == key_) return 0.0;
  const auto start = std::chrono::steady_clock::now();
  const bool methods_stale = !renderer_ || key.lmax != key_.lmax || key.envmap != key_.envmap;
  renderer_.reset();  // release the old frame's GPU memory before allocating the new
  const app::EnvmapInput& env = envmaps_.at(key.envmap);
  render::RenderSettings settings;
  settings.width = key.width;
  settings.height = key.height;
  settings.mirror_mode = mirror_mode_;
  settings.irradiance_sh = env.irradiance_sh;
  settings.fxaa = true;
  settings.exposure = key.exposure;
  settings.footprint_scale = key.footprint_scale;
  app::PrecomputeOptions choices = choices_;
  choices.lmax = key.lmax;
  // E_L, the ISD tables and the cube maps depend on L and the envmap only: a resize or an exposure
  // change keeps them.
  if (methods_stale) {
    methods_ = render::RenderSettings{};
    methods_.mirror_mode = mirror_mode_;
    prepared_ = app::precompute(choices, env.envmap, scene_, methods_);
  }
  settings.cubemap = methods_.cubemap;
  settings.isd = methods_.isd;
  settings.adaptive_paths = methods_.adaptive_paths;
  settings.isd_buckets = methods_.isd_buckets;
  settings.residual = methods_.residual;
  renderer_ = std::make_unique<render::Renderer>(context_, scene_, prepared_.shadingEnvmap(env.envmap), settings);
  key_ = key;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

ImageRGB ViewRenderer::render(const scene::Camera& camera, ViewMethod method, int ssaa, render::FrameTimings* timings) {
  const render::CameraFrame frame =
      render::makeCameraFrame(camera, key_.width, key_.height, app::nearPlaneFor(scene_, camera));
  return renderer_->render(frame, frameRequest(method, ssaa), timings);
}

}  // namespace isd::view
