// Loading glTF 2.0 (.gltf with external or data-URI buffers, and .glb) into a Scene.
// Every failure throws isd::Error naming the file and the problem (exit codes in core/error.h):
// missing/unreadable file -> kFileAccess; malformed JSON, truncated GLB, accessor or buffer view out
// of range, index past the vertex count, a URI escaping the scene's folder, NaN/Inf positions ->
// kBadScene. Nothing is ever half-loaded.
//
// Policy details (implemented in the files named):
//   - URIs (scene_uri.h): only data: URIs and relative paths inside the scene's folder; absolute
//     paths, schemes, '..' escapes and symlinks leading outside are refused (kBadScene). A missing
//     referenced buffer, or a missing base-colour image, is kFileAccess naming it.
//   - extensionsRequired (gltf_precheck.cpp): KHR_texture_transform, KHR_materials_* and
//     KHR_lights_punctual are accepted with a warning and ignored (the renderer uses geometry and
//     base colour only; ToyCar requires KHR_texture_transform for a fabric's tiling, which we
//     drop). Anything else required (Draco, meshopt, quantization, basisu, webp...) is refused.
//   - Only base-colour images are decoded (RGBA8); other images are never decoded, and a missing
//     one is only a warning. Sparse accessors are refused.
//   - Sizes (scene_limits.h): files and buffers up to 1 GiB, 2^25 vertices and triangles in all,
//     textures up to 16384 per side and 2^26 pixels, node depth 256; checked before allocating.
//   - Skipped primitives (non-TRIANGLES, no POSITION, singular transform), ignored extensions and
//     non-perspective cameras are reported in Scene::warnings, for the caller to print.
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
