#include "view/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace isd::view {
namespace {

constexpr float kRadiansPerPixel = 0.008f;
constexpr float kZoomPerStep = 0.9f;
// Keeps the view direction off the vertical: up is +Y, and a camera looking straight up or down
// has no defined right vector (docs/conventions.md).
constexpr float kMaxElevation = 1.5f;  // radians, about 86 degrees

}  // namespace

void OrbitCamera::orbit(double dx, double dy) {
  glm::vec3 offset = camera_.eye - camera_.target;
  const float distance = glm::length(offset);
  if (distance <= 0.0f) return;
  // Turn about the vertical axis (dragging right moves the eye to the left around the target) ...
  glm::mat4 yaw = glm::rotate(glm::mat4(1.0f), -static_cast<float>(dx) * kRadiansPerPixel, glm::vec3(0, 1, 0));
  offset = glm::vec3(yaw * glm::vec4(offset, 0.0f));
  // ... then tilt, clamped below the poles.
  const float elevation = std::asin(std::clamp(offset.y / distance, -1.0f, 1.0f));
  const float wanted = std::clamp(elevation + static_cast<float>(dy) * kRadiansPerPixel, -kMaxElevation, kMaxElevation);
  const glm::vec3 horizontal = glm::normalize(glm::vec3(offset.x, 0.0f, offset.z) + glm::vec3(1e-12f, 0, 0));
  offset = distance * (std::cos(wanted) * horizontal + glm::vec3(0.0f, std::sin(wanted), 0.0f));
  camera_.eye = camera_.target + offset;
}

void OrbitCamera::pan(double dx, double dy, int height) {
  const glm::vec3 forward = camera_.target - camera_.eye;
  const float distance = glm::length(forward);
  if (distance <= 0.0f || height <= 0) return;
  const glm::vec3 f = forward / distance;
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, f);
  // One pixel of motion moves the scene point under the cursor (at the target's depth) by one pixel.
  const float world_per_pixel = 2.0f * distance * std::tan(glm::radians(camera_.yfov_degrees) / 2.0f) / height;
  const glm::vec3 shift = world_per_pixel * (-static_cast<float>(dx) * right + static_cast<float>(dy) * up);
  camera_.eye += shift;
  camera_.target += shift;
}

void OrbitCamera::zoom(double steps) {
  const float scale = std::pow(kZoomPerStep, static_cast<float>(steps));
  camera_.eye = camera_.target + (camera_.eye - camera_.target) * scale;
}

}  // namespace isd::view
