#include "view/split_view.h"

#include <algorithm>

#include "core/error.h"
#include "core/tonemap.h"

namespace isd::view {
namespace {

void putPixel(std::vector<uint8_t>& rgb, int width, int x, int y, uint8_t r, uint8_t g, uint8_t b) {
  uint8_t* p = &rgb[(static_cast<size_t>(y) * width + x) * 3];
  p[0] = r, p[1] = g, p[2] = b;
}

// A zoomed copy (nearest texel, so pixels stay visible as squares: aliasing is what one inspects)
// of the area around the spot, in a framed square placed beside the cursor where it fits.
void drawMagnifier(std::vector<uint8_t>& rgb, const std::vector<uint8_t>& source, int width, int height,
                   const Overlays& o) {
  const int size = std::min(o.magnifier_size, std::min(width, height) / 2);  // leaves room to see around it
  const int zoom = std::max(1, o.magnifier_zoom);
  int left = o.magnifier_x + 24, top = o.magnifier_y + 24;  // below-right of the cursor ...
  if (left + size > width) left = o.magnifier_x - 24 - size;  // ... else on the other side
  if (top + size > height) top = o.magnifier_y - 24 - size;
  left = std::clamp(left, 0, width - size);
  top = std::clamp(top, 0, height - size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const int sx = std::clamp(o.magnifier_x + (x - size / 2) / zoom, 0, width - 1);
      const int sy = std::clamp(o.magnifier_y + (y - size / 2) / zoom, 0, height - 1);
      const uint8_t* p = &source[(static_cast<size_t>(sy) * width + sx) * 3];
      const bool frame = x < 2 || y < 2 || x >= size - 2 || y >= size - 2;
      if (frame)
        putPixel(rgb, width, left + x, top + y, 255, 200, 0);
      else
        putPixel(rgb, width, left + x, top + y, p[0], p[1], p[2]);
    }
}

}  // namespace

ImageRGB composeSplit(const ImageRGB& left, const ImageRGB& right, int divider_x) {
  if (left.width != right.width || left.height != right.height)
    throw Error(ExitCode::kInternal, "split-screen halves differ in size");
  ImageRGB out = right;
  const int columns = std::clamp(divider_x, 0, left.width);
  for (int y = 0; y < left.height; ++y) std::copy(left.at(0, y), left.at(0, y) + 3 * columns, out.at(0, y));
  return out;
}

std::vector<uint8_t> displayBytes(const ImageRGB& image, float exposure, const Overlays& overlays) {
  std::vector<uint8_t> rgb = tonemapToSrgb8(image, exposure);
  if (overlays.divider_x >= 0 && overlays.divider_x < image.width)
    for (int y = 0; y < image.height; ++y)
      for (int x = std::max(0, overlays.divider_x - 1); x <= std::min(image.width - 1, overlays.divider_x); ++x)
        putPixel(rgb, image.width, x, y, 255, 255, 255);
  if (overlays.magnifier_x >= 0 && overlays.magnifier_y >= 0 && overlays.magnifier_x < image.width &&
      overlays.magnifier_y < image.height) {
    const std::vector<uint8_t> source = rgb;  // magnify the frame, not the magnifier being drawn
    drawMagnifier(rgb, source, image.width, image.height, overlays);
  }
  return rgb;
}

}  // namespace isd::view
