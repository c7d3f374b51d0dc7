#include <cmath>
#include <string>

#include "core/error.h"
#include "scene/gltf_loader.h"

namespace isd::scene {

Camera frameCamera(const Scene& scene, float yfov_degrees) {
  if (!(yfov_degrees > 0.0f && yfov_degrees < 180.0f))
    throw Error(ExitCode::kUsage, "field of view " + std::to_string(yfov_degrees) + " is not in (0, 180) degrees");
  const glm::vec3 centre = 0.5f * (scene.bbox_min + scene.bbox_max);
  // The bounding sphere of the box; a scene that is a single point still gets a tiny radius so
  // the camera does not sit on it.
  float radius = 0.5f * glm::length(scene.bbox_max - scene.bbox_min);
  if (!(radius > 0.0f)) radius = 1e-3f * std::max(1.0f, glm::length(centre));
  // At this distance the sphere exactly fills the vertical field of view (and the wider
  // horizontal one of a landscape image); 5% margin keeps silhouettes off the border.
  const float half_fov = 0.5f * glm::radians(yfov_degrees);
  const float distance = 1.05f * radius / std::sin(half_fov);
  // From the front (+Z side, looking down -Z as a default glTF camera does), 14 degrees above.
  const glm::vec3 from_centre = glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));
  Camera camera;
  camera.name = "framed from the bounding box";
  camera.eye = centre + distance * from_centre;
  camera.target = centre;
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.yfov_degrees = yfov_degrees;
  return camera;
}

}  // namespace isd::scene
