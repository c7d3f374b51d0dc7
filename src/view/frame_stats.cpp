#include "view/frame_stats.h"

#include <algorithm>
#include <cstdio>

namespace isd::view {

std::string describeTimings(const render::FrameTimings& t) {
  char text[256];
  if (t.gbuffer_ms == 0 && t.shade_ms == 0) {  // SSAA: one submission for all samples
    std::snprintf(text, sizeof text, "%.0f ms", t.frame_ms);
    return text;
  }
  int n = std::snprintf(text, sizeof text, "%.0f ms (G-buffer %.0f, shading %.0f", t.frame_ms, t.gbuffer_ms, t.shade_ms);
  if (t.curvature_ms > 0) n += std::snprintf(text + n, sizeof text - n, ", curvature %.0f, filter %.0f", t.curvature_ms, t.isd_ms);
  if (t.fxaa_ms > 0) n += std::snprintf(text + n, sizeof text - n, ", FXAA %.0f", t.fxaa_ms);
  std::snprintf(text + n, sizeof text - n, ", read-back %.0f)", t.readback_ms);
  return text;
}

std::string FrameStats::summary() const {
  std::string out;
  for (auto [label, times] : frame_ms_) {
    std::sort(times.begin(), times.end());
    char line[160];
    std::snprintf(line, sizeof line, "  %-12s %4zu frame(s), median %.1f ms\n", label.c_str(), times.size(),
                  times[times.size() / 2]);
    out += line;
  }
  return out;
}

}  // namespace isd::view
