// Checks made on the glTF JSON before tinygltf sees it, for everything tinygltf would otherwise
// read, open or decode unchecked: the glTF version, extensionsRequired, every buffer's source
// (GLB chunk, data: URI of the right size, or a file inside the scene's folder), every buffer
// view's range, image references and the base-colour texture chain. Accessors are checked later,
// on the loaded data (accessor_reader.h).
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/glb_container.h"

namespace isd::scene {

struct PrecheckResult {
  std::set<int> base_color_images;    // image indices some material uses as baseColorTexture
  std::vector<std::string> warnings;  // accepted-but-ignored extensions and the like
};

// Throws isd::Error (kBadScene, or kFileAccess for a referenced file that is missing) naming
// `source` and the offending element.
PrecheckResult precheckGltf(const nlohmann::json& document, const GltfContainer& container,
                            const std::filesystem::path& base_dir, const std::string& source);

}  // namespace isd::scene
