// Everything the user can change in the viewer besides the camera: which methods are shown, the
// split-screen divider, the magnifier and the renderer parameters (L, exposure, envmap, SSAA N).
#pragma once

#include <cstddef>

#include "view/view_methods.h"

namespace isd::view {

struct ViewState {
  ViewMethod left = ViewMethod::kIsd;    // the method shown (the left half in split mode)
  ViewMethod right = ViewMethod::kNone;  // the right half in split mode
  bool split = false;
  double divider = 0.5;                  // divider position, fraction of the width
  bool magnifier = true;                 // follows the cursor while it is in the window
  int ssaa = 4;                          // N of SSAA N x N
  int lmax = 15;
  int footprint_scale = 1;               // 1 or 2: --footprint 1x|2x for ISD and the cube map
  float exposure = 1.0f;
  size_t envmap = 0;                     // index into the --env list

  int dividerColumn(int width) const { return static_cast<int>(divider * width + 0.5); }
};

}  // namespace isd::view
