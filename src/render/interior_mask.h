#pragma once
// Which mirror pixels are "interior": where a reflection filter is judged, because the pixel shows
// one smooth piece of mirror and no geometric edge (docs/results.md "Interior mirror pixels").
#include <vector>

#include "core/image.h"

namespace isd::render {

struct InteriorMasks {
  // The pixel and its 8 neighbours are mirror pixels with the same surface id.
  ImageRGB same_surface;
  // As same_surface, and the 3x3 neighbourhood is one smooth, visible sheet of that surface: no
  // neighbour's normal turns by more than the crease angle (shared.h kCreaseCosine), and along each
  // of the four lines through the pixel (x, y, both diagonals) the positions continue smoothly,
  // |p+ + p- - 2p| <= |p+ - p-| / 3 (the two steps differ by at most 2x). This rejects what the
  // surface id cannot see: a mesh occluding itself (far floor ripples, the torus's inner rim) and
  // creases, which are geometric edges inside one surface.
  ImageRGB continuous;
};

// position: RGBA per pixel, xyz world position, w surface id; normal: RGBA, xyz unit normal;
// mirror: whether the pixel is a mirror pixel. Border pixels are never interior.
InteriorMasks computeInteriorMasks(int width, int height, const std::vector<float>& position,
                                   const std::vector<float>& normal, const std::vector<bool>& mirror);

}  // namespace isd::render
