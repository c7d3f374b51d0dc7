// One frame of a method: `none` (G-buffer + shading), `ssaa` (N x N jittered G-buffer + shading
// samples, box filter) or `isd` (G-buffer + shading + curvature + ISD), read back as linear HDR.
// The renderer owns every GPU resource of a (scene, envmap, resolution); frames only re-record,
// and only the passes a configured method needs are created.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>

#include <glm/glm.hpp>

#include "core/image.h"
#include "gpu/context.h"
#include "gpu/timestamp_queries.h"
#include "render/camera_setup.h"
#include "render/cubemap_pass.h"
#include "render/curvature_pass.h"
#include "render/envmap_texture.h"
#include "render/fxaa_pass.h"
#include "render/gbuffer_pass.h"
#include "render/gpu_scene.h"
#include "render/isd_pass.h"
#include "render/pixel_lists.h"
#include "render/residual_pass.h"
#include "render/shade_pass.h"
#include "scene/scene.h"

namespace isd::render {

// What the ISD method needs beyond the envmap texture.
struct IsdSetup {
  IsdTableData table;
  sh::ShCoefficientsRGB env;  // windowed, lmax == table.lmax
  IsdVariant variant = IsdVariant::kGenerated;
  sh::DirectionUsage usage = sh::kDefaultUsage;  // the table's decomposition
  std::filesystem::path shader_cache_dir;
};

struct RenderSettings {
  int width = 640;
  int height = 480;
  int mirror_mode = shared::kMirrorAll;
  // Band 0-2 SH of the envmap convolved with the clamped cosine / pi (for diffuse surfaces).
  std::array<glm::vec3, 9> irradiance_sh{};
  std::optional<IsdSetup> isd;  // set to enable Method::kIsd (builds the curvature and ISD passes)
  // Adaptive ISD (src/sh/adaptive_paths.h): with a path table, Method::kIsd sorts mirror pixels
  // into paths and runs one pass per path in use: delta and cubature with `isd` (degree L), ISD
  // bucket b with isd_buckets[b] (its degree's table and the env truncated to it; the last
  // bucket is `isd` itself and may be left empty). Without it, plain ISD.
  std::optional<sh::AdaptivePathTable> adaptive_paths;
  std::vector<std::optional<IsdSetup>> isd_buckets;
  std::optional<CubeFaces> cubemap;  // set to enable Method::kCubemap (curvature + cube-map passes)
  // Full-frequency hybrid: with `isd`, the residual E - E_L (equirect, render/residual_pass.h),
  // integrated over each pixel's footprint and added to ISD's result.
  std::optional<ResidualMap> residual;
  bool residual_exact_taps = false;  // map every residual tap exactly (to check the series; slower)
  bool fxaa = false;            // build the tonemap + FXAA passes (FrameRequest::fxaa)
  // Where the footprint comes from (isd, cubemap): 1, the frame's G-buffer; 2, a second G-buffer at
  // twice the resolution, four samples per pixel (curvature.comp, docs/method.md).
  int footprint_scale = 1;
  float exposure = 1.0f;        // the display transform FXAA runs after
};

enum class Method { kNone, kSsaa, kIsd, kCubemap };

struct FrameRequest {
  Method method = Method::kNone;
  int ssaa = 1;  // N for N x N supersampling (box filter, sample centres of an N x N grid)
  int fxaa_preset = 0;  // 0: no FXAA; 12 or 39: FXAA 3.11 quality preset after the method
};

struct FrameTimings {
  double gbuffer_ms = 0;    // each pass its own fence-timed submission (none, isd)
  // Vulkan timestamps around the G-buffer render passes (graphics work, where lavapipe's
  // timestamps are right), summed over an SSAA frame's samples; 0 where the queue has none.
  double gbuffer_timestamp_ms = 0;
  double footprint_gbuffer_ms = 0;  // --footprint 2x: the 2x G-buffer's own submission (fence)
  double shade_ms = 0;
  double curvature_ms = 0;  // isd
  double isd_ms = 0;        // isd (or the cube-map pass for cubemap); includes residual_ms
  double residual_ms = 0;   // isd with a residual map: the residual pass
  double fxaa_ms = 0;       // tonemap + FXAA
  double frame_ms = 0;      // all GPU work of the frame
  double readback_ms = 0;
  IsdPathCounts isd_paths;  // isd: plain ISD's per-pixel decisions, summed over table passes
  // Adaptive ISD: pixels and fence-timed milliseconds of each path (index sh::kPath*).
  std::array<uint32_t, shared::kMaxPixelLists> path_pixels{};
  std::array<double, shared::kMaxPixelLists> path_ms{};
  uint32_t mirror_pixels = 0;  // isd, cubemap: the listed mirror pixels
  uint32_t residual_exact_pixels = 0;  // the residual pass's pixels whose taps were mapped exactly
};

constexpr int kMaxSsaa = 32;

// Sub-pixel offset (in pixels, from the pixel centre) of sample (i, j) of an N x N grid.
glm::vec2 ssaaOffset(int i, int j, int n);

// The per-pixel kernel of the last ISD frame, for --aov output and tests.
struct KernelImages {
  ImageRGB reflected;      // r at the pixel centre, reflect(v, n) from the G-buffer
  ImageRGB kernel_centre;  // the kernel's centre direction: the box mean of r (curvature.comp)
  ImageRGB major_axis;   // t
  ImageRGB sigmas;       // (sigma_major, sigma_minor, sigma_minor / sigma_major), radians
  ImageRGB normal_dx;    // dn/dx
  ImageRGB normal_dy;    // dn/dy
  // 1 on interior mirror pixels (render/interior_mask.h): one smooth, visible sheet of one mirror
  // surface in the 3x3 neighbourhood, where ISD filters reflections rather than geometric edges.
  ImageRGB interior_mirror;
  // 1 where the 3x3 neighbourhood has one surface id only (the looser, earlier definition, which
  // counts a mesh's self-occlusion and creases as interior), for comparison.
  ImageRGB interior_same_surface;
};

class Renderer {
 public:
  // `envmap` is what the shading pass samples: the full map, or E_L for the band-limited comparison.
  Renderer(gpu::Context& context, const scene::Scene& scene, const ImageRGB& envmap, const RenderSettings& settings);

  ImageRGB render(const CameraFrame& camera, const FrameRequest& request = {}, FrameTimings* timings = nullptr);
  KernelImages readKernelImages();
  double isdShaderGenerationMs() const;
  bool isdShaderFromCache() const;  // every ISD shader of this renderer came from the cache
  bool hasMirrors() const { return has_mirrors_; }  // false: isd and cubemap render as none
  bool hasCurvaturePass() const { return curvature_ != nullptr; }
  int isdPipelineCount() const { return (isd_ ? 1 : 0) + static_cast<int>(path_passes_.size()); }
  float cubemapAnisotropy() const { return cubemap_ ? cubemap_->anisotropy() : 0.0f; }

 private:
  void writeUniforms(const CameraFrame& camera);
  void createIsdPasses(gpu::Context& context, const IsdSetup& full, const sh::AdaptivePathTable* paths);
  void recordSample(VkCommandBuffer cmd, const CameraFrame& camera, glm::vec2 offset, float weight,
                    bool accumulate, uint32_t sample) const;
  // `pass` between the begin and end timestamps of pair `sample`.
  void recordGbuffer(VkCommandBuffer cmd, const GbufferPass& pass, const shared::GbufferPush& push,
                     uint32_t sample) const;
  // FXAA's output is display-encoded; it is mapped back to linear so every method's image is linear.
  // clamp_negative: the full-frequency hybrid's sum, clamped at zero (render() says why).
  ImageRGB readBack(FrameTimings& timings, bool display_encoded, bool clamp_negative);

  gpu::Context& context_;
  RenderSettings settings_;
  bool has_mirrors_ = false;
  glm::vec3 last_eye_{0.0f};  // the last frame's eye, for KernelImages::reflected
  GpuScene scene_;
  EnvmapTexture envmap_;
  gpu::Buffer uniforms_;  // shared::ShadeUniforms, host visible
  gpu::Image output_;
  std::unique_ptr<GbufferPass> gbuffer_;
  std::unique_ptr<GbufferPass> fine_gbuffer_;  // --footprint 2x only
  std::unique_ptr<ShadePass> shade_;
  std::unique_ptr<CurvaturePass> curvature_;
  std::unique_ptr<PixelLists> lists_;
  std::unique_ptr<IsdPass> isd_;  // plain ISD
  struct PathPass {
    uint32_t path;
    std::unique_ptr<IsdPass> pass;
  };
  std::vector<PathPass> path_passes_;  // adaptive ISD, one per path the table uses
  std::unique_ptr<CubemapPass> cubemap_;
  std::unique_ptr<ResidualPass> residual_;  // full-frequency hybrid
  std::unique_ptr<FxaaPass> fxaa_;
  std::unique_ptr<gpu::TimestampQueries> timestamps_;  // one pair per G-buffer pass of a frame
};

// Whether any surface of `scene` is a mirror under `mirror_mode` (shared::kMirror*).
bool sceneHasMirrors(const scene::Scene& scene, int mirror_mode);

// Checks a requested resolution against the documented limit (16384) and the device's limits;
// throws isd::Error(kUsage or kDeviceLimit) with the numbers.
void checkResolution(const gpu::Context& context, int width, int height);

}  // namespace isd::render
