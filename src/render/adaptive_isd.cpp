#include "render/adaptive_isd.h"

#include <chrono>
#include <cstdio>

#include "core/error.h"
#include "sh/directions.h"

namespace isd::render {

void addAdaptiveIsd(RenderSettings& settings, const sh::AdaptivePathParams& params, AdaptiveIsdTiming* timing) {
  if (!settings.isd) throw Error(ExitCode::kInternal, "adaptive ISD needs the degree-L ISD setup");
  auto start = std::chrono::steady_clock::now();
  const IsdSetup& full = *settings.isd;
  if (params.usage != full.usage) throw Error(ExitCode::kInternal, "adaptive path costs and ISD table disagree on the decomposition");
  sh::AdaptivePathTable paths = sh::buildAdaptivePathTable(full.env, params);
  std::vector<bool> used(paths.bucket_degrees.size(), false);
  for (uint32_t path : paths.path)
    if (path >= sh::kPathIsdBase) used[path - sh::kPathIsdBase] = true;
  settings.isd_buckets.assign(paths.bucket_degrees.size(), std::nullopt);
  std::string description;
  for (size_t b = 0; b + 1 < paths.bucket_degrees.size(); ++b) {
    if (!used[b]) continue;
    const int degree = paths.bucket_degrees[b];
    IsdTableTiming table_timing;
    settings.isd_buckets[b] =
        makeIsdSetup(degree, sh::truncateCoefficients(full.env, degree), full.variant, full.usage, &table_timing);
    description += (description.empty() ? "" : "; ") + std::string("L = ") + std::to_string(degree) + " table " +
                   table_timing.description.substr(0, table_timing.description.find(','));
  }
  settings.adaptive_paths = std::move(paths);
  if (timing) {
    timing->ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    timing->description = description.empty() ? "no lower-degree bucket in use" : description;
  }
}

std::string adaptiveStatistics(const sh::AdaptivePathTable& paths, const FrameTimings& timings) {
  std::string line = "adaptive ISD paths:";
  double bands = 0.0, directions = 0.0;
  uint32_t total = 0;
  const int lmax = paths.lmax;
  for (uint32_t path = 0; path < sh::kPathIsdBase + paths.bucket_degrees.size(); ++path) {
    const uint32_t pixels = timings.path_pixels[path];
    const int degree = path < sh::kPathIsdBase ? lmax : paths.bucket_degrees[path - sh::kPathIsdBase];
    const int evaluations = path == sh::kPathDelta      ? 1
                            : path == sh::kPathCubature ? 5
                                                        : sh::directionCount(degree, paths.params.usage);
    const std::string name = path == sh::kPathDelta      ? "delta"
                             : path == sh::kPathCubature ? "cubature"
                                                         : "ISD L=" + std::to_string(degree);
    total += pixels;
    bands += double(pixels) * (degree + 1);
    directions += double(pixels) * evaluations;
    if (pixels == 0 && timings.path_ms[path] == 0.0) continue;
    char part[96];
    if (path < sh::kPathIsdBase && timings.residual_ms > 0.0)  // E through the residual pass's taps
      std::snprintf(part, sizeof(part), " %s %u (in the residual pass)", name.c_str(), pixels);
    else
      std::snprintf(part, sizeof(part), " %s %u (%.1f ms)", name.c_str(), pixels, timings.path_ms[path]);
    line += part;
  }
  char tail[160];
  std::snprintf(tail, sizeof(tail), "; per mirror pixel %.2f bands, %.2f directions (plain ISD: %d, %d)",
                total ? bands / total : 0.0, total ? directions / total : 0.0, lmax + 1, sh::directionCount(lmax, paths.params.usage));
  return line + tail;
}

}  // namespace isd::render
