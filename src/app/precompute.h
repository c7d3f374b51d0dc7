// The one-off work before the GPU for `isd render` and `isd view`: E_L, the --lmax auto choice,
// the cube map, the ISD tables, the adaptive path table and the hybrid's residual map, each
// through its disk cache (render/derived_cache.h), with one log line per step saying what was
// reused and what was built, and the total precomputation time. Shared so that the viewer
// renders exactly what the headless tool renders.
#pragma once

#include <string>

#include "app/render_inputs.h"
#include "render/band_limited_env.h"
#include "render/renderer.h"
#include "sh/adaptive_paths.h"

namespace isd::app {

struct PrecomputeOptions {
  bool cubemap = false;        // bake the cube map (Method::kCubemap)
  bool isd = false;            // ISD tables etc. (Method::kIsd)
  bool env_full = false;       // --env-mode full
  int lmax = 15;               // 0: --lmax auto
  double lmax_tolerance = 0.05;
  int lmax_auto_cap = 30;      // --lmax auto stays within the fast generated shaders
  sh::Window window = sh::kDefaultWindow;
  std::string variant = "auto";  // auto|generated|generic
  sh::DirectionUsage directions = sh::kDefaultUsage;  // --isd-directions pairs|general
  std::string adaptive = "on";   // on|bands|off
  sh::AdaptivePathParams adaptive_params;
};

struct Precomputed {
  int lmax = 0;                      // the degree used (chosen when --lmax auto)
  std::string variant;               // the ISD shader variant chosen
  render::BandLimitedEnv band_limited;  // E_L; empty for --env-mode full without ISD
  bool env_full = false;
  double ms = 0;                     // every step's time
  // What the shading pass samples: E_L, or the original envmap with --env-mode full.
  const ImageRGB& shadingEnvmap(const ImageRGB& envmap) const { return env_full ? envmap : band_limited.image; }
};

// Fills settings.cubemap / isd / adaptive_paths / isd_buckets as the method needs (none of them
// for a scene without mirrors) and returns E_L.
Precomputed precompute(const PrecomputeOptions& options, const ImageRGB& envmap, const scene::Scene& scene,
                       render::RenderSettings& settings);

}  // namespace isd::app
