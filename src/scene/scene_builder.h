// Flattening a loaded glTF model into the renderer's Scene: walks the chosen scene's node
// hierarchy (TRS or matrix transforms), transforms each TRIANGLES primitive to world space
// (normals by the inverse transpose, winding flipped under mirroring transforms), computes
// area-weighted normals where NORMAL is missing, and collects materials, base-colour textures,
// perspective cameras and the world bounding box.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/scene.h"

namespace isd::scene {

// Throws isd::Error(kBadScene) naming `source` for invalid references, non-finite positions or
// transforms, indices past the vertex count, cycles, sizes beyond scene_limits.h, or nothing to draw.
Scene buildScene(const tinygltf::Model& model, const std::map<int, Texture>& decoded_images,
                 const std::string& source);

}  // namespace isd::scene
