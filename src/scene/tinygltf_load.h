// Running tinygltf on a prechecked document, sandboxed: its file callbacks only open files inside
// the scene's folder (through io::readFileBytes and its size limit), and its image callback
// decodes only the base-colour images, to RGBA8, with a size limit. tinygltf's own messages are
// wrapped into isd::Error(kBadScene) naming the file.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <tiny_gltf.h>

#include "scene/glb_container.h"
#include "scene/scene.h"

namespace isd::scene {

struct TinygltfResult {
  tinygltf::Model model;
  std::map<int, Texture> decoded_images;  // glTF image index -> RGBA8 (base-colour images only)
  std::vector<std::string> warnings;
};

TinygltfResult loadWithTinygltf(const GltfContainer& container, const std::filesystem::path& base_dir,
                                const std::string& source, const std::set<int>& base_color_images);

}  // namespace isd::scene
