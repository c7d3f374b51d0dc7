#include "view/view_renderer.h"

#include <chrono>
#include <cstdio>

#include "render/isd_shader_source.h"

namespace isd::view {

ViewRenderer::ViewRenderer(gpu::Context& context, const scene::Scene& scene, std::vector<app::EnvmapInput> envmaps,
                           app::MethodChoices choices, int mirror_mode)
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
  app::MethodChoices choices = choices_;
  choices.lmax = key.lmax;
  // The generated ISD shader stops at kMaxGeneratedDegree; above it the generic one takes over
  // (as `isd render --isd-variant auto` does).
  if (key.lmax > render::kMaxGeneratedDegree) choices.isd_variant = "generic";
  // E_L, the ISD table and the cube map depend on L and the envmap only: a resize or an exposure
  // change keeps them.
  if (methods_stale) {
    render::RenderSettings methods;
    prepared_ = app::prepareMethods(env.envmap, choices, methods);
    cubemap_ = std::move(methods.cubemap);
    isd_ = std::move(methods.isd);
  }
  settings.cubemap = cubemap_;
  settings.isd = isd_;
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
