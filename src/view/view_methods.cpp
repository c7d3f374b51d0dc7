#include "view/view_methods.h"

#include "core/error.h"

namespace isd::view {

render::FrameRequest frameRequest(ViewMethod method, int ssaa) {
  render::FrameRequest request;
  switch (method) {
    case ViewMethod::kNone: request.method = render::Method::kNone; break;
    case ViewMethod::kFxaa:  // FXAA is the plain lookup, post-processed (as `isd render --method fxaa`)
      request.method = render::Method::kNone;
      request.fxaa_preset = 12;
      break;
    case ViewMethod::kCubemap: request.method = render::Method::kCubemap; break;
    case ViewMethod::kIsd: request.method = render::Method::kIsd; break;
    case ViewMethod::kSsaa:
      request.method = render::Method::kSsaa;
      request.ssaa = ssaa;
      break;
  }
  return request;
}

std::string methodLabel(ViewMethod method, int ssaa) {
  switch (method) {
    case ViewMethod::kNone: return "none";
    case ViewMethod::kFxaa: return "FXAA";
    case ViewMethod::kCubemap: return "cube map";
    case ViewMethod::kIsd: return "ISD";
    case ViewMethod::kSsaa: return "SSAA " + std::to_string(ssaa) + "x" + std::to_string(ssaa);
  }
  return "?";
}

ViewMethod parseViewMethod(const std::string& name) {
  if (name == "none") return ViewMethod::kNone;
  if (name == "fxaa") return ViewMethod::kFxaa;
  if (name == "cubemap") return ViewMethod::kCubemap;
  if (name == "isd") return ViewMethod::kIsd;
  if (name == "ssaa") return ViewMethod::kSsaa;
  throw Error(ExitCode::kUsage, "method '" + name + "' is not known to the viewer (none, fxaa, cubemap, isd, ssaa)");
}

}  // namespace isd::view
