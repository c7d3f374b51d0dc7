// From a pinhole camera to the two forms the passes need: a world->clip matrix for rasterization
// and the per-pixel ray basis for the shading pass. Both implement the one pixel convention of
// docs/conventions.md, so a rasterized pixel and its camera ray agree.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace isd::render {

struct CameraFrame {
  glm::vec3 eye;
  glm::vec3 forward;       // unit
  glm::vec3 right_scaled;  // unit right * tan(fov/2) * width/height
  glm::vec3 up_scaled;     // unit up * tan(fov/2)
  glm::mat4 view_projection;  // reverse-Z, infinite far plane: depth = near / view distance
  float near_plane;
};

// Throws isd::Error(kUsage) for a degenerate camera (eye == target, fov outside (0, 180),
// up parallel to the view direction is resolved by picking another up).
CameraFrame makeCameraFrame(const scene::Camera& camera, int width, int height, float near_plane);

// The camera ray through a (possibly jittered) pixel position, in the same convention as the
// shading pass; used by CPU oracles in the tests.
glm::vec3 cameraRay(const CameraFrame& frame, float pixel_x, float pixel_y, int width, int height);

}  // namespace isd::render
