// A linear-HDR RGB float image, row 0 at the top. The one image type shared by the loaders, the
// math core (projection/reconstruction), the renderer's read-back and the tests.
#pragma once

#include <cstddef>
#include <vector>

namespace isd {

struct ImageRGB {
  int width = 0;
  int height = 0;
  std::vector<float> texels;  // width * height * 3, interleaved RGB, row-major from the top row

  ImageRGB() = default;
  ImageRGB(int w, int h) : width(w), height(h), texels(static_cast<size_t>(w) * h * 3, 0.0f) {}

  size_t index(int x, int y) const { return (static_cast<size_t>(y) * width + x) * 3; }
  float* at(int x, int y) { return &texels[index(x, y)]; }
  const float* at(int x, int y) const { return &texels[index(x, y)]; }
  bool empty() const { return width <= 0 || height <= 0; }
};

}  // namespace isd
