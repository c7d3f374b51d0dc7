// The viewer's key and mouse bindings: input events in, changes to the view state and the camera
// out, with what the change requires (a new render, only a new display of the last one, ...).
#pragma once

#include "view/glfw_window.h"
#include "view/orbit_camera.h"
#include "view/view_state.h"

namespace isd::view {

constexpr const char* kViewKeysHelp =
    "keys:  1..5 method: 1 none, 2 FXAA, 3 cube map, 4 ISD, 5 SSAA N   (Shift+1..5: the right half)\n"
    "       S split screen on/off (drag the divider with the left button)   M magnifier on/off\n"
    "       [ ] SSAA N down/up   , . L down/up   - = exposure down/up   E next envmap\n"
    "       F footprint 1x/2x (ISD, cube map: the kernel from a 2x G-buffer)\n"
    "       R reset camera   P screenshot (EXR + PNG, as isd render writes)   H this help   Esc/Q quit\n"
    "mouse: left drag orbit, right or middle drag (or Shift+left) pan, wheel zoom\n";

struct ControlResult {
  bool render = false;      // the scene must be rendered again (camera, method, L, ...)
  bool display = false;     // only the overlays changed (magnifier, divider while dragging)
  bool screenshot = false;
  bool quit = false;
};

class ViewControls {
 public:
  // `envmap_count`: how many envmaps E cycles through.
  explicit ViewControls(size_t envmap_count) : envmap_count_(envmap_count) {}

  ControlResult apply(const InputEvents& events, int width, int height, ViewState& state, OrbitCamera& camera);

 private:
  void applyKey(const KeyPress& key, ViewState& state, OrbitCamera& camera, ControlResult& result) const;

  size_t envmap_count_;
  bool dragging_divider_ = false;
  double last_cursor_x_ = -1, last_cursor_y_ = -1;
};

}  // namespace isd::view
