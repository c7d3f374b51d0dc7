// The renderer behind the window, rebuilt when what it was built for changes: the frame size
// (window resize), the SH degree L, the envmap or the exposure (FXAA runs after the tonemap).
// One Renderer serves every method, so switching methods or comparing two side by side costs no
// rebuild. The per-method data comes from app::precompute, exactly as in `isd render` (adaptive ISD
// included, with its defaults).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/precompute.h"
#include "app/render_inputs.h"
#include "gpu/context.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "view/view_methods.h"

namespace isd::view {

struct RendererKey {
  int width = 0, height = 0;
  int lmax = 15;
  size_t envmap = 0;
  float exposure = 1.0f;
  int footprint_scale = 1;
  bool operator==(const RendererKey&) const = default;
};

class ViewRenderer {
 public:
  ViewRenderer(gpu::Context& context, const scene::Scene& scene, std::vector<app::EnvmapInput> envmaps,
               app::PrecomputeOptions choices, int mirror_mode);

  // Rebuilds when `key` differs from the current one; returns the milliseconds spent (0: reused).
  double ensure(const RendererKey& key);
  ImageRGB render(const scene::Camera& camera, ViewMethod method, int ssaa, render::FrameTimings* timings);

  size_t envmapCount() const { return envmaps_.size(); }
  const std::string& envmapSource(size_t index) const { return envmaps_[index].source; }

 private:
  gpu::Context& context_;
  const scene::Scene& scene_;
  std::vector<app::EnvmapInput> envmaps_;
  app::PrecomputeOptions choices_;
  int mirror_mode_;
  RendererKey key_;
  app::Precomputed prepared_;
  render::RenderSettings methods_;  // the precomputed per-method parts of the settings
  std::unique_ptr<render::Renderer> renderer_;
};

}  // namespace isd::view
