#include "app/precompute.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "render/adaptive_isd.h"
#include "render/derived_cache.h"
#include "render/envmap_sampling.h"
#include "render/isd_shader_source.h"
#include "render/isd_table.h"
#include "render/residual_pass.h"

namespace isd::app {
namespace {

// Bright residual detail (render/residual_detail.h) is where level 1 misses level 0 by more than
// this many mean radiances: on the default sky the sun and not the horizon (measured at 10x: 0.03 %
// of the sphere against 2.9 % at 1x the mean). Swept on the benchmark's four scenes (docs/method.md):
// from 10 to 40 interior RMSE moved by at most 0.3 % while the taps fell by 5-22 %; at 80 the
// teapot's rose by 5 %, so 40 sits a factor of two below where the denser taps start to matter.
constexpr double kBrightDetailFactor = 40.0;

}  // namespace

Precomputed precompute(const PrecomputeOptions& options, const ImageRGB& envmap, const scene::Scene& scene,
                       render::RenderSettings& settings) {
  Precomputed result;
  result.env_full = options.env_full;
  const uint64_t key = render::envmapKey(envmap);
  result.lmax = options.lmax;
  if (options.lmax == 0) {
    render::CacheReport report;
    const render::EnvSpectrum spectrum =
        render::cachedSpectrum(envmap, key, render::kMaxIsdDegree, &report);
    result.lmax = sh::smallestDegreeWithin(spectrum.band_energy, spectrum.total_energy, options.lmax_tolerance,
                               options.lmax_auto_cap);
    double kept = 0.0;
    for (int l = 0; l <= result.lmax; ++l) kept += spectrum.band_energy[l];
    std::printf("--lmax auto: L = %d drops %.2f%% of the tonemapped envmap's energy (tolerance %.2f%%, cap %d); "
                "spectrum %s in %.1f ms\n",
                result.lmax, 100.0 * (1.0 - kept / spectrum.total_energy), 100.0 * options.lmax_tolerance,
                options.lmax_auto_cap, report.text.c_str(), report.ms);
    result.ms += report.ms;
  }
  result.variant = options.variant;
  if (result.variant == "auto") result.variant = result.lmax <= render::kMaxGeneratedDegree ? "generated" : "generic";
  if (result.variant == "generated" && result.lmax > render::kMaxGeneratedDegree)
    throw Error(ExitCode::kUsage, "--isd-variant generated goes up to --lmax " +
                                      std::to_string(render::kMaxGeneratedDegree) + " (see --help)");

  // ISD always integrates E_L; with --env-mode full it is the hybrid's low-frequency part.
  if (!options.env_full || options.isd) {
    render::CacheReport report;
    result.band_limited = render::cachedBandLimitedEnv(envmap, key, result.lmax, options.window, &report);
    std::printf("E_L (lmax %d, window %s): %s in %.1f ms\n", result.lmax, sh::windowName(options.window),
                report.text.c_str(), report.ms);
    result.ms += report.ms;
  }
  if (!(options.isd || options.cubemap) || !render::sceneHasMirrors(scene, settings.mirror_mode)) return result;

  // E_L has no detail finer than ~pi/L: 4(L+1) texels per face edge (at least 64, background
  // §7); the full map keeps its own resolution (a quarter of its width per face edge).
  auto cubeSize = [&](bool full) {
    int size = 1;
    const int wanted = full ? std::max(64, envmap.width / 4) : std::max(64, 4 * (result.lmax + 1));
    while (size < wanted) size *= 2;
    return size;
  };
  const std::string band_key = "sh" + std::to_string(result.lmax) + sh::windowName(options.window);
  if (options.cubemap) {
    const int size = cubeSize(options.env_full);
    render::CacheReport report;
    const sh::ShCoefficientsRGB& coefficients = result.band_limited.coefficients;
    if (options.env_full)
      settings.cubemap = render::cachedCube(key, "full", size, [&](glm::vec3 d) {
        return render::sampleEquirectBilinear(envmap, d);
      }, &report);
    else
      settings.cubemap = render::cachedCube(key, band_key, size,
                                            [&](glm::vec3 d) { return render::evaluateShAt(coefficients, d); }, &report);
    std::printf("cube map (%d^2 per face, %zu mips): %s in %.1f ms\n", size, settings.cubemap->levels.size(),
                report.text.c_str(), report.ms);
    result.ms += report.ms;
  }
  if (!options.isd) return result;

  render::IsdTableTiming table_timing;
  const render::IsdVariant variant = result.variant == "generic" ? render::IsdVariant::kGeneric : render::IsdVariant::kGenerated;
  settings.isd =
      render::makeIsdSetup(result.lmax, result.band_limited.coefficients, variant, options.directions, &table_timing);
  std::printf("ISD table: %s in %.1f ms\n", table_timing.description.c_str(), table_timing.ms);
  result.ms += table_timing.ms;
  if (options.env_full) {
    render::CacheReport report;
    const ImageRGB residual = render::cachedImage(key, "residual_" + band_key, [&] {
      return render::residualImage(envmap, result.band_limited.coefficients);
    }, &report);
    std::printf("residual E - E_L (%dx%d): %s in %.1f ms\n", residual.width, residual.height, report.text.c_str(),
                report.ms);
    result.ms += report.ms;
    // Taps closer than a texel where level 1 misses the residual by more than kBrightDetailFactor x
    // the mean radiance (a light inside a texel); adaptive runs also space them by a coarse mip
    // level wherever that level is the residual to within the adaptive tolerance of the mean.
    const auto start = std::chrono::steady_clock::now();
    const std::array<double, 3>& dc = result.band_limited.coefficients.rgb[0];
    const double mean = std::max(0.0, (0.2126 * dc[0] + 0.7152 * dc[1] + 0.0722 * dc[2]) / (2.0 * std::sqrt(M_PI)));
    render::ResidualDetailThresholds thresholds;
    thresholds.bright = static_cast<float>(kBrightDetailFactor * mean);
    if (options.adaptive != "off") thresholds.smooth = static_cast<float>(options.adaptive_params.tolerance * mean);
    settings.residual = render::makeResidualMap(residual, envmap, thresholds);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("residual mip chain and detail levels (taps denser than a texel where level 1 misses by > %.4g, by "
                "a coarse level where within %.4g; mean radiance %.4g) in %.1f ms\n",
                thresholds.bright, thresholds.smooth, mean, ms);
    result.ms += ms;
  }
  if (options.adaptive != "off") {
    render::AdaptiveIsdTiming adaptive_timing;
    sh::AdaptivePathParams params = options.adaptive_params;
    params.cubature = options.adaptive == "on";
    params.usage = options.directions;
    render::addAdaptiveIsd(settings, params, &adaptive_timing);
    std::printf("adaptive ISD (%s, tolerance %g): path table and bucket setups in %.1f ms (%s)\n",
                params.cubature ? "delta, cubature, ISD ladder" : "delta and ISD ladder", params.tolerance,
                adaptive_timing.ms, adaptive_timing.description.c_str());
    result.ms += adaptive_timing.ms;
  }
  return result;
}

}  // namespace isd::app
