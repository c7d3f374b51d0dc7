// Mouse camera of the viewer: orbit about the target, zoom towards it, pan in the view plane.
// Each motion edits the eye and target vectors directly (no yaw/pitch/distance state): a camera
// that has not been moved is bit for bit the one it started from, so the first frame equals
// `isd render` with the same camera flags.
#pragma once

#include "scene/scene.h"

namespace isd::view {

class OrbitCamera {
 public:
  explicit OrbitCamera(const scene::Camera& start) : start_(start), camera_(start) {}

  // Cursor motion in pixels over a viewport `height` pixels tall.
  void orbit(double dx, double dy);
  void pan(double dx, double dy, int height);
  void zoom(double steps);  // positive: closer
  void reset() { camera_ = start_; }
  const scene::Camera& camera() const { return camera_; }

 private:
  scene::Camera start_;
  scene::Camera camera_;
};

}  // namespace isd::view
