#include "app/render_inputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "content/default_envmap.h"
#include "content/default_scene.h"
#include "core/error.h"
#include "io/envmap_io.h"
#include "scene/gltf_loader.h"
#include "render/irradiance.h"

namespace isd::app {

RenderInputs loadRenderInputs(const Args& args) {
  RenderInputs inputs;
  inputs.scene = loadSceneInput(args.get("scene"));
  EnvmapInput env = loadEnvmapInput(args.get("env"));
  inputs.envmap = std::move(env.envmap);
  inputs.envmap_source = std::move(env.source);
  inputs.irradiance_sh = env.irradiance_sh;
  return inputs;
}

scene::Scene loadSceneInput(const std::optional<std::string>& path) {
  if (path) return scene::loadGltfFile(*path);
  std::vector<uint8_t> glb = content::makeDefaultSceneGlb();
  return scene::loadGltfFromMemory(glb, ".", "default scene");
}

EnvmapInput loadEnvmapInput(const std::optional<std::string>& path) {
  EnvmapInput input;
  if (path) {
    io::EnvLoadReport report;
    input.envmap = io::loadEnvmap(*path, &report);
    input.source = *path;
    if (report.clamped_texels > 0)
      std::printf("envmap: clamped %zu negative or non-finite texels of %s to 0\n", report.clamped_texels,
                  path->c_str());
  } else {
    input.envmap = content::makeDefaultEnvmap();
    input.source = "default sky";
  }
  input.irradiance_sh = render::diffuseIrradianceSh(input.envmap);
  return input;
}

scene::Camera chooseCamera(const Args& args, const scene::Scene& scene) {
  auto eye = args.getVector3("eye");
  auto target = args.getVector3("target");
  if (eye.has_value() != target.has_value()) throw Error(ExitCode::kUsage, "--eye and --target go together");
  if (args.has("camera") && eye) throw Error(ExitCode::kUsage, "--camera and --eye/--target exclude each other");

  scene::Camera camera;
  if (eye) {
    camera.eye = glm::vec3((*eye)[0], (*eye)[1], (*eye)[2]);
    camera.target = glm::vec3((*target)[0], (*target)[1], (*target)[2]);
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.yfov_degrees = 45.0f;
  } else if (args.has("camera")) {
    int index = args.getInt("camera", 0);
    if (index < 0 || index >= static_cast<int>(scene.cameras.size()))
      throw Error(ExitCode::kUsage, "--camera " + std::to_string(index) + ": " + scene.source + " has " +
                                        std::to_string(scene.cameras.size()) + " camera(s)");
    camera = scene.cameras[index];
  } else if (!scene.cameras.empty()) {
    camera = scene.cameras.front();
  } else {
    camera = scene::frameCamera(scene, 45.0f);
  }
  if (args.has("fov")) camera.yfov_degrees = static_cast<float>(args.getDouble("fov", 45.0));
  if (args.has("orbit")) {
    // Turn the eye about the vertical axis through the target (camera paths for the benchmark).
    const float angle = glm::radians(static_cast<float>(args.getDouble("orbit", 0.0)));
    glm::vec3 offset = camera.eye - camera.target;
    const float c = std::cos(angle), s = std::sin(angle);
    camera.eye = camera.target + glm::vec3(c * offset.x + s * offset.z, offset.y, -s * offset.x + c * offset.z);
  }
  if (!(camera.yfov_degrees > 0.0f && camera.yfov_degrees < 180.0f))
    throw Error(ExitCode::kUsage, "--fov must lie in (0, 180) degrees");
  return camera;
}

float nearPlaneFor(const scene::Scene& scene, const scene::Camera& camera) {
  float diagonal = glm::length(scene.bbox_max - scene.bbox_min);
  glm::vec3 centre = 0.5f * (scene.bbox_min + scene.bbox_max);
  float distance = glm::length(camera.eye - centre);
  // Reverse-Z float depth is precise to ~1e-7 relative at any distance, so the near plane only has
  // to be in front of the nearest geometry; keep it a small fraction of the scene size.
  return std::max(1e-6f, std::min(1e-3f * std::max(diagonal, distance), 0.01f * distance));
}

}  // namespace isd::app
