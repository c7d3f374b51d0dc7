// Everything adaptive ISD needs before the GPU (src/sh/adaptive_paths.h): the path table for
// the envmap and tolerance, and an ISD setup (table + env truncated to the degree) for every
// lower-degree bucket the table uses. The top bucket and the delta and cubature paths use the
// plain degree-L setup.
#pragma once

#include <string>

#include "render/isd_table.h"
#include "sh/adaptive_paths.h"

namespace isd::render {

struct AdaptiveIsdTiming {
  double ms = 0;
  std::string description;  // which bucket tables were built or read from the cache
};

// Fills settings.adaptive_paths and settings.isd_buckets; settings.isd must hold degree L.
void addAdaptiveIsd(RenderSettings& settings, const sh::AdaptivePathParams& params, AdaptiveIsdTiming* timing);

// The statistics line of an adaptive frame: pixels per path, average bands and directions per
// mirror pixel, and the time of each path's pass.
std::string adaptiveStatistics(const sh::AdaptivePathTable& paths, const FrameTimings& timings);

}  // namespace isd::render
