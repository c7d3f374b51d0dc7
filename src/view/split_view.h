// What the window shows, built on the CPU from the renderer's linear frames:
//   - the split composite: columns left of the divider from one method, the rest from the other
//     (still linear HDR, so a screenshot of it is the same kind of EXR/PNG `isd render` writes);
//   - the display bytes: that image through the one fixed tonemap, with the divider line and the
//     magnifier drawn on top (overlays exist only on screen and in the window PNG).
#pragma once

#include <cstdint>
#include <vector>

#include "core/image.h"

namespace isd::view {

// Columns [0, divider_x) from `left`, the rest from `right` (both the same size).
ImageRGB composeSplit(const ImageRGB& left, const ImageRGB& right, int divider_x);

struct Overlays {
  int divider_x = -1;            // < 0: no divider line
  int magnifier_x = -1, magnifier_y = -1;  // centre of the magnified spot; < 0: no magnifier
  int magnifier_zoom = 4;
  int magnifier_size = 160;      // side of the magnifier square on screen, pixels
};

// 8-bit sRGB RGB bytes of `image` (core/tonemap.h) with the overlays drawn.
std::vector<uint8_t> displayBytes(const ImageRGB& image, float exposure, const Overlays& overlays);

}  // namespace isd::view
