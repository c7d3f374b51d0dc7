// Sizes the scene loader agrees to handle, checked before anything of that size is allocated.
// They are far above every real scene we render (the largest shared one has 109k triangles) and
// keep a hostile file from exhausting memory.
#pragma once

#include <cstdint>

namespace isd::scene {

constexpr uint64_t kMaxSceneFileBytes = uint64_t{1} << 30;   // .gltf/.glb and each .bin: 1 GiB
constexpr uint64_t kMaxSceneVertices = uint64_t{1} << 25;    // 32 Mi vertices (1.3 GB as Vertex)
constexpr uint64_t kMaxSceneTriangles = uint64_t{1} << 25;   // 32 Mi triangles
constexpr int kMaxTextureSide = 16384;
constexpr uint64_t kMaxTexturePixels = uint64_t{1} << 26;    // 64 Mi pixels (256 MiB as RGBA8)
constexpr int kMaxNodeDepth = 256;                           // deeper hierarchies are refused

}  // namespace isd::scene
