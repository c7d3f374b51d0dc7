#include "render/camera_setup.h"

#include <cmath>

#include "core/error.h"

namespace isd::render {

CameraFrame makeCameraFrame(const scene::Camera& camera, int width, int height, float near_plane) {
  glm::vec3 view = camera.target - camera.eye;
  if (!(glm::length(view) > 0.0f) || !std::isfinite(glm::length(view)))
    throw Error(ExitCode::kUsage, "camera eye and target must differ and be finite");
  if (!(camera.yfov_degrees > 0.0f && camera.yfov_degrees < 180.0f))
    throw Error(ExitCode::kUsage, "field of view must lie in (0, 180) degrees");
  glm::vec3 forward = glm::normalize(view);
  glm::vec3 up_hint = camera.up;
  if (glm::length(glm::cross(forward, up_hint)) < 1e-4f) up_hint = glm::vec3(0.0f, 0.0f, -1.0f);
  if (glm::length(glm::cross(forward, up_hint)) < 1e-4f) up_hint = glm::vec3(1.0f, 0.0f, 0.0f);
  glm::vec3 right = glm::normalize(glm::cross(forward, up_hint));
  glm::vec3 up = glm::cross(right, forward);

  float tan_half = std::tan(glm::radians(camera.yfov_degrees) * 0.5f);
  float aspect = static_cast<float>(width) / static_cast<float>(height);

  CameraFrame frame;
  frame.eye = camera.eye;
  frame.forward = forward;
  frame.right_scaled = right * tan_half * aspect;
  frame.up_scaled = up * tan_half;
  frame.near_plane = near_plane;

  // View coordinates (x right, y up, z forward). Clip: x/(tan*aspect), -y/tan (row 0 is the top,
  // Vulkan's NDC y points down), z = near, w = view depth -> depth = near/z (reverse-Z).
  glm::mat4 view_matrix(1.0f);  // rows: right, up, forward (glm is column-major: m[col][row])
  for (int i = 0; i < 3; ++i) {
    view_matrix[i][0] = right[i];
    view_matrix[i][1] = up[i];
    view_matrix[i][2] = forward[i];
  }
  view_matrix[3][0] = -glm::dot(right, camera.eye);
  view_matrix[3][1] = -glm::dot(up, camera.eye);
  view_matrix[3][2] = -glm::dot(forward, camera.eye);

  glm::mat4 projection(0.0f);
  projection[0][0] = 1.0f / (tan_half * aspect);
  projection[1][1] = -1.0f / tan_half;
  projection[3][2] = near_plane;  // clip z = near (constant)
  projection[2][3] = 1.0f;        // clip w = view z
  frame.view_projection = projection * view_matrix;
  return frame;
}

glm::vec3 cameraRay(const CameraFrame& frame, float pixel_x, float pixel_y, int width, int height) {
  float ndc_x = 2.0f * pixel_x / static_cast<float>(width) - 1.0f;
  float ndc_y = 1.0f - 2.0f * pixel_y / static_cast<float>(height);
  return glm::normalize(frame.forward + ndc_x * frame.right_scaled + ndc_y * frame.up_scaled);
}

}  // namespace isd::render
