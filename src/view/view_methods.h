// The methods a viewer user switches between, and how each maps onto a renderer FrameRequest.
#pragma once

#include <string>

#include "render/renderer.h"

namespace isd::view {

// In key order: 1 none, 2 FXAA, 3 cube map, 4 ISD, 5 SSAA N.
enum class ViewMethod { kNone, kFxaa, kCubemap, kIsd, kSsaa };
constexpr int kViewMethodCount = 5;

render::FrameRequest frameRequest(ViewMethod method, int ssaa);
// Short label for the title bar, e.g. "ISD", "SSAA 4x4".
std::string methodLabel(ViewMethod method, int ssaa);
// --method's spelling as `isd render` takes it (none, fxaa, cubemap, isd, ssaa).
ViewMethod parseViewMethod(const std::string& name);

}  // namespace isd::view
