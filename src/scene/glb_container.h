// Splitting a glTF document into its JSON text and (for GLB) its binary chunk, with our own
// checks of the GLB layout: tinygltf's are incomplete (it lets the BIN chunk's 8-byte header run
// past the declared length), so a truncated or inconsistent GLB is refused here first.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace isd::scene {

struct GltfContainer {
  bool is_glb = false;
  std::string_view json;           // the JSON text (whole input for .gltf)
  std::span<const uint8_t> glb;    // for GLB: the bytes up to the declared length
  std::span<const uint8_t> bin;    // for GLB: the BIN chunk's payload, possibly empty
  std::vector<std::string> warnings;
};

bool hasGlbMagic(std::span<const uint8_t> bytes);

// Throws isd::Error(kBadScene) naming `source` for a truncated or malformed GLB.
GltfContainer splitGltfContainer(std::span<const uint8_t> bytes, const std::string& source);

}  // namespace isd::scene
