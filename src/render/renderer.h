// One frame of `--method none`: G-buffer pass, then the shading pass, read back as linear HDR.
// The renderer owns every GPU resource of a (scene, envmap, resolution); frames only re-record.
#pragma once

#include <array>
#include <memory>

#include <glm/glm.hpp>

#include "core/image.h"
#include "gpu/context.h"
#include "render/camera_setup.h"
#include "render/envmap_texture.h"
#include "render/gbuffer_pass.h"
#include "render/gpu_scene.h"
#include "render/shade_pass.h"
#include "scene/scene.h"

namespace isd::render {

struct RenderSettings {
  int width = 640;
  int height = 480;
  int mirror_mode = shared::kMirrorAll;
  // Band 0-2 SH of the envmap convolved with the clamped cosine / pi (for diffuse surfaces).
  std::array<glm::vec3, 9> irradiance_sh{};
};

struct FrameTimings {
  double gbuffer_ms = 0;  // fence-timed submission
  double shade_ms = 0;    // fence-timed submission
  double readback_ms = 0;
};

class Renderer {
 public:
  Renderer(gpu::Context& context, const scene::Scene& scene, const ImageRGB& envmap, const RenderSettings& settings);

  ImageRGB render(const CameraFrame& camera, FrameTimings* timings = nullptr);

 private:
  gpu::Context& context_;
  RenderSettings settings_;
  GpuScene scene_;
  EnvmapTexture envmap_;
  gpu::Image output_;
  std::unique_ptr<GbufferPass> gbuffer_;
  std::unique_ptr<ShadePass> shade_;
};

// Checks a requested resolution against the documented limit (16384) and the device's limits;
// throws isd::Error(kUsage or kDeviceLimit) with the numbers.
void checkResolution(const gpu::Context& context, int width, int height);

}  // namespace isd::render
