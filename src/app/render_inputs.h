// What `isd render` (and later commands that render) read before touching the GPU: the scene,
// the envmap, its diffuse irradiance, and the camera chosen from the flags.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "app/args.h"
#include "core/image.h"
#include "scene/scene.h"

namespace isd::app {

struct RenderInputs {
  scene::Scene scene;
  ImageRGB envmap;
  std::string envmap_source;
  std::array<glm::vec3, 9> irradiance_sh{};  // band 0-2, cosine-convolved, divided by pi
};

// --scene / --env, or the built-in default scene and envmap when absent.
RenderInputs loadRenderInputs(const Args& args);

// The two halves of loadRenderInputs, for commands that load several envmaps (`isd view`).
scene::Scene loadSceneInput(const std::optional<std::string>& path);  // nullopt: the built-in scene
struct EnvmapInput {
  ImageRGB envmap;
  std::string source;
  std::array<glm::vec3, 9> irradiance_sh{};
};
EnvmapInput loadEnvmapInput(const std::optional<std::string>& path);  // nullopt: the built-in sky

// --eye/--target/--fov, else --camera INDEX, else the glTF's first camera, else a framing camera;
// then --orbit DEG turns the eye about the vertical axis through the target.
scene::Camera chooseCamera(const Args& args, const scene::Scene& scene);

// A near plane small against the scene (reverse-Z keeps depth precision at any near/far ratio).
float nearPlaneFor(const scene::Scene& scene, const scene::Camera& camera);

}  // namespace isd::app
