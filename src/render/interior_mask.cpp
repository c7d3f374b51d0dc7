#include "render/interior_mask.h"

#include <cmath>

#include "shared.h"

namespace isd::render {
namespace {

struct Texel {
  float x, y, z, w;
};

Texel texel(const std::vector<float>& rgba, int width, int x, int y) {
  const size_t i = 4 * (static_cast<size_t>(y) * width + x);
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

float length(float x, float y, float z) { return std::sqrt(x * x + y * y + z * z); }

}  // namespace

InteriorMasks computeInteriorMasks(int width, int height, const std::vector<float>& position,
                                   const std::vector<float>& normal, const std::vector<bool>& mirror) {
  InteriorMasks masks{ImageRGB(width, height), ImageRGB(width, height)};
  auto set = [](ImageRGB& image, int x, int y) {
    for (int c = 0; c < 3; ++c) *(image.at(x, y) + c) = 1.0f;
  };
  for (int y = 1; y + 1 < height; ++y)
    for (int x = 1; x + 1 < width; ++x) {
      const Texel p = texel(position, width, x, y), n = texel(normal, width, x, y);
      bool same = true, smooth = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          same = same && mirror[static_cast<size_t>(y + dy) * width + x + dx] &&
                 texel(position, width, x + dx, y + dy).w == p.w;
          const Texel m = texel(normal, width, x + dx, y + dy);
          smooth = smooth && n.x * m.x + n.y * m.y + n.z * m.z >= shared::kCreaseCosine;
        }
      if (!same) continue;
      set(masks.same_surface, x, y);
      static constexpr int kLines[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
      for (const auto& line : kLines) {
        const Texel a = texel(position, width, x + line[0], y + line[1]);
        const Texel b = texel(position, width, x - line[0], y - line[1]);
        const float second = length(a.x + b.x - 2 * p.x, a.y + b.y - 2 * p.y, a.z + b.z - 2 * p.z);
        const float first = length(a.x - b.x, a.y - b.y, a.z - b.z);
        smooth = smooth && second <= first / 3.0f;
      }
      if (smooth) set(masks.continuous, x, y);
    }
  return masks;
}

}  // namespace isd::render
