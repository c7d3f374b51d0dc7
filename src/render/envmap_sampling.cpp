#include "render/envmap_sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sh/frame.h"

namespace isd::render {

glm::vec3 sampleEquirectBilinear(const ImageRGB& envmap, glm::vec3 d) {
  d = glm::normalize(d);
  const double u = 0.5 + std::atan2(d.x, -d.z) / (2.0 * std::numbers::pi);
  const double v = std::acos(std::clamp<double>(d.y, -1.0, 1.0)) / std::numbers::pi;
  const double px = u * envmap.width - 0.5, py = v * envmap.height - 0.5;
  const int x0 = static_cast<int>(std::floor(px)), y0 = static_cast<int>(std::floor(py));
  const float tx = static_cast<float>(px - x0), ty = static_cast<float>(py - y0);
  auto texel = [&](int x, int y) {
    x = ((x % envmap.width) + envmap.width) % envmap.width;  // wrap in u
    y = std::clamp(y, 0, envmap.height - 1);                  // clamp in v
    const float* t = envmap.at(x, y);
    return glm::vec3(t[0], t[1], t[2]);
  };
  glm::vec3 top = glm::mix(texel(x0, y0), texel(x0 + 1, y0), tx);
  glm::vec3 bottom = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), tx);
  return glm::mix(top, bottom, ty);
}

glm::vec3 evaluateShAt(const sh::ShCoefficientsRGB& coefficients, glm::vec3 d) {
  std::array<double, 3> value = sh::evaluateExpansion(coefficients, sh::toShFrame(sh::Vec3{d.x, d.y, d.z}));
  return glm::vec3(value[0], value[1], value[2]);
}

}  // namespace isd::render
