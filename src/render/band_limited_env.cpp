#include "render/band_limited_env.h"

#include <algorithm>
#include <chrono>

#include "sh/sh_projection.h"

namespace isd::render {

BandLimitedEnv makeBandLimitedEnv(const ImageRGB& envmap, int lmax, sh::Window window) {
  using Clock = std::chrono::steady_clock;
  BandLimitedEnv result;
  auto start = Clock::now();
  result.coefficients = sh::applyWindow(sh::projectEquirect(envmap, lmax), window);
  auto projected = Clock::now();
  const int width = std::max(512, 8 * (lmax + 1));
  result.image = sh::reconstructEquirect(result.coefficients, width, width / 2);
  auto reconstructed = Clock::now();
  result.project_ms = std::chrono::duration<double, std::milli>(projected - start).count();
  result.reconstruct_ms = std::chrono::duration<double, std::milli>(reconstructed - projected).count();
  return result;
}

}  // namespace isd::render
