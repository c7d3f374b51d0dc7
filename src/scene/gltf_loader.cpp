// The loader's pipeline, each stage in its own file: read bytes -> split GLB/JSON
// (glb_container) -> parse JSON -> precheck references, URIs and ranges (gltf_precheck) ->
// tinygltf in a sandbox (tinygltf_load) -> flatten into a Scene (scene_builder).
#include "scene/gltf_loader.h"

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/file_bytes.h"
#include "scene/glb_container.h"
#include "scene/gltf_precheck.h"
#include "scene/scene_builder.h"
#include "scene/scene_limits.h"
#include "scene/tinygltf_load.h"

namespace isd::scene {

Scene loadGltfFile(const std::filesystem::path& path) {
  const std::vector<uint8_t> bytes = io::readFileBytes(path, kMaxSceneFileBytes, ExitCode::kBadScene);
  return loadGltfFromMemory(bytes, path.parent_path(), path.string());
}

Scene loadGltfFromMemory(std::span<const uint8_t> bytes, const std::filesystem::path& base_dir,
                         const std::string& display_name) {
  if (bytes.empty()) throw Error(ExitCode::kBadScene, "'" + display_name + "' is empty, not a glTF file");
  if (bytes.size() > kMaxSceneFileBytes)
    throw Error(ExitCode::kBadScene, "'" + display_name + "' is larger than the " +
                                         std::to_string(kMaxSceneFileBytes) + "-byte limit");
  const GltfContainer container = splitGltfContainer(bytes, display_name);

  nlohmann::json document;
  try {
    document = nlohmann::json::parse(container.json.begin(), container.json.end());
  } catch (const nlohmann::json::exception& failure) {
    throw Error(ExitCode::kBadScene, "'" + display_name + "' is not valid glTF: invalid JSON: " + failure.what());
  }
  PrecheckResult precheck;
  try {
    precheck = precheckGltf(document, container, base_dir, display_name);
  } catch (const nlohmann::json::exception& failure) {
    throw Error(ExitCode::kBadScene, "'" + display_name + "': malformed glTF: " + failure.what());
  }

  TinygltfResult loaded = loadWithTinygltf(container, base_dir, display_name, precheck.base_color_images);
  Scene scene = buildScene(loaded.model, loaded.decoded_images, display_name);

  std::vector<std::string> warnings = container.warnings;
  warnings.insert(warnings.end(), precheck.warnings.begin(), precheck.warnings.end());
  warnings.insert(warnings.end(), loaded.warnings.begin(), loaded.warnings.end());
  warnings.insert(warnings.end(), scene.warnings.begin(), scene.warnings.end());
  scene.warnings = std::move(warnings);
  return scene;
}

}  // namespace isd::scene
