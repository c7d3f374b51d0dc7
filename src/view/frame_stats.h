// Frame times per shown method, for the title bar and for the summary printed on exit (the
// figures the README quotes are these medians).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "render/renderer.h"

namespace isd::view {

// "512 ms (G-buffer 48, shading 15, curvature 40, ISD 460)": the passes a method ran.
std::string describeTimings(const render::FrameTimings& timings);

class FrameStats {
 public:
  void add(const std::string& label, double frame_ms) { frame_ms_[label].push_back(frame_ms); }
  // One line per method: label, frames rendered, median frame time.
  std::string summary() const;

 private:
  std::map<std::string, std::vector<double>> frame_ms_;
};

}  // namespace isd::view
