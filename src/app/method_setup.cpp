#include "app/method_setup.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "render/envmap_sampling.h"
#include "render/isd_table.h"

namespace isd::app {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

PreparedMethods prepareMethods(const ImageRGB& envmap, const MethodChoices& choices, render::RenderSettings& settings) {
  PreparedMethods prepared;
  if (choices.band_limited) {
    prepared.band_limited = render::makeBandLimitedEnv(envmap, choices.lmax, choices.window);
    std::printf("E_L: lmax %d, window %s: projection %.1f ms, reconstruction %.1f ms\n", choices.lmax,
                sh::windowName(choices.window), prepared.band_limited.project_ms,
                prepared.band_limited.reconstruct_ms);
  }
  const render::BandLimitedEnv& band_limited = prepared.band_limited;
  if (choices.cubemap) {
    auto bake_start = std::chrono::steady_clock::now();
    // E_L has no detail finer than ~pi/L: 4(L+1) texels per face edge (at least 64, background
    // §7); the full map keeps its own resolution (a quarter of its width per face edge).
    int size = 1;
    const int wanted = choices.band_limited ? std::max(64, 4 * (choices.lmax + 1)) : std::max(64, envmap.width / 4);
    while (size < wanted) size *= 2;
    if (choices.band_limited)
      settings.cubemap = render::bakeCube(size, [&](glm::vec3 d) { return render::evaluateShAt(band_limited.coefficients, d); });
    else
      settings.cubemap = render::bakeCube(size, [&](glm::vec3 d) { return render::sampleEquirectBilinear(envmap, d); });
    std::printf("cube map: %d^2 per face, %zu mips, baked in %.1f ms\n", size, settings.cubemap->levels.size(),
                msSince(bake_start));
  }
  if (choices.isd) {
    render::IsdTableTiming table_timing;
    settings.isd = render::makeIsdSetup(
        choices.lmax, band_limited.coefficients,
        choices.isd_variant == "generic" ? render::IsdVariant::kGeneric : render::IsdVariant::kGenerated, &table_timing);
    std::printf("ISD table: %s in %.1f ms\n", table_timing.description.c_str(), table_timing.ms);
  }
  return prepared;
}

}  // namespace isd::app
