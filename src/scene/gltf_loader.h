// Loading glTF 2.0 (.gltf with external or data-URI buffers, and .glb) into a Scene.
// Every failure throws isd::Error naming the file and the problem (exit codes in core/error.h):
// missing/unreadable file -> kFileAccess; malformed JSON, truncated GLB, accessor or buffer view out
// of range, index past the vertex count, a URI escaping the scene's folder, NaN/Inf positions ->
// kBadScene. Nothing is ever half-loaded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "scene/scene.h"

namespace isd::scene {

Scene loadGltfFile(const std::filesystem::path& path);

// `bytes` is a .glb (binary) or .gltf (JSON) document; relative URIs resolve inside `base_dir`.
Scene loadGltfFromMemory(std::span<const uint8_t> bytes, const std::filesystem::path& base_dir,
                         const std::string& display_name);

// A camera that frames the scene's bounding box from the front (looking along -Z, slightly above),
// so scenes from 14 cm to 60 units across all fill the view.
Camera frameCamera(const Scene& scene, float yfov_degrees);

}  // namespace isd::scene
