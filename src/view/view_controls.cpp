#include "view/view_controls.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/isd_table.h"
#include "render/renderer.h"

namespace isd::view {
namespace {

constexpr int kDividerGrabPixels = 8;
constexpr float kExposureStep = 1.25f;

}  // namespace

void ViewControls::applyKey(const KeyPress& key, ViewState& state, OrbitCamera& camera, ControlResult& result) const {
  const bool shift = (key.mods & GLFW_MOD_SHIFT) != 0;
  if (key.key >= GLFW_KEY_1 && key.key < GLFW_KEY_1 + kViewMethodCount) {
    const ViewMethod method = static_cast<ViewMethod>(key.key - GLFW_KEY_1);
    if (shift) {
      state.right = method;
      state.split = true;
    } else {
      state.left = method;
    }
    result.render = true;
    return;
  }
  switch (key.key) {
    case GLFW_KEY_S: state.split = !state.split; result.render = true; break;
    case GLFW_KEY_M: state.magnifier = !state.magnifier; result.display = true; break;
    case GLFW_KEY_LEFT_BRACKET: state.ssaa = std::max(1, state.ssaa - 1); result.render = true; break;
    case GLFW_KEY_RIGHT_BRACKET: state.ssaa = std::min(render::kMaxSsaa, state.ssaa + 1); result.render = true; break;
    case GLFW_KEY_COMMA: state.lmax = std::max(1, state.lmax - 1); result.render = true; break;
    case GLFW_KEY_PERIOD: state.lmax = std::min(render::kMaxIsdDegree, state.lmax + 1); result.render = true; break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: state.exposure /= kExposureStep; result.render = true; break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: state.exposure *= kExposureStep; result.render = true; break;
    case GLFW_KEY_F: state.footprint_scale = 3 - state.footprint_scale; result.render = true; break;
    case GLFW_KEY_E: state.envmap = (state.envmap + 1) % envmap_count_; result.render = true; break;
    case GLFW_KEY_R: camera.reset(); result.render = true; break;
    case GLFW_KEY_P:
    case GLFW_KEY_F12: result.screenshot = true; break;
    case GLFW_KEY_H: std::fputs(kViewKeysHelp, stdout); break;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: result.quit = true; break;
    default: break;
  }
}

ControlResult ViewControls::apply(const InputEvents& events, int width, int height, ViewState& state,
                                  OrbitCamera& camera) {
  ControlResult result;
  for (const KeyPress& key : events.keys) applyKey(key, state, camera, result);

  // A left press on the divider starts dragging it; anywhere else it starts an orbit.
  if (events.left_pressed)
    dragging_divider_ = state.split && events.cursor_x >= 0 &&
                        std::abs(events.cursor_x - state.dividerColumn(width)) <= kDividerGrabPixels;
  if (!events.left_down) dragging_divider_ = false;

  const bool moved = events.drag_dx != 0 || events.drag_dy != 0;
  if (moved && dragging_divider_ && width > 0) {
    state.divider = std::clamp(events.cursor_x / width, 0.0, 1.0);
    result.display = true;  // both halves are already rendered full-frame: only re-compose
  } else if (moved && (events.right_down || events.middle_down || (events.left_down && events.shift_held))) {
    camera.pan(events.drag_dx, events.drag_dy, height);
    result.render = true;
  } else if (moved && events.left_down) {
    camera.orbit(events.drag_dx, events.drag_dy);
    result.render = true;
  }
  if (events.scroll != 0) {
    camera.zoom(events.scroll);
    result.render = true;
  }
  if (state.magnifier && (events.cursor_x != last_cursor_x_ || events.cursor_y != last_cursor_y_)) result.display = true;
  last_cursor_x_ = events.cursor_x;
  last_cursor_y_ = events.cursor_y;
  return result;
}

}  // namespace isd::view
