// The per-method data a Renderer needs beyond the scene and the envmap, built from the same
// choices `isd render` takes on its command line: the band-limited E_L (--env-mode sh), the baked
// cube map (cubemap) and the ISD decomposition table and shader (isd). Shared by `isd render` and
// `isd view`, so the viewer renders exactly what the headless tool renders.
#pragma once

#include <string>

#include "core/image.h"
#include "render/band_limited_env.h"
#include "render/renderer.h"
#include "sh/window.h"

namespace isd::app {

struct MethodChoices {
  int lmax = 15;
  sh::Window window = sh::Window::kHann;
  bool band_limited = true;               // --env-mode sh: every method sees E_L
  std::string isd_variant = "generated";  // "generated" or "generic" (already resolved from "auto")
  bool cubemap = false;                   // bake the cube map (Method::kCubemap)
  bool isd = false;                       // build the ISD table (Method::kIsd)
};

struct PreparedMethods {
  render::BandLimitedEnv band_limited;  // empty unless choices.band_limited
  // What the shading pass samples: E_L, or the original envmap when there is no E_L.
  const ImageRGB& shadingEnvmap(const ImageRGB& envmap) const {
    return band_limited.image.empty() ? envmap : band_limited.image;
  }
};

// Fills settings.cubemap and settings.isd as `choices` ask and prints one line per step (E_L,
// cube map, ISD table) with its time.
PreparedMethods prepareMethods(const ImageRGB& envmap, const MethodChoices& choices, render::RenderSettings& settings);

}  // namespace isd::app
