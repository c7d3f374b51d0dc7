// One glTF TRIANGLES primitive read into local-space arrays: positions (checked finite), normals
// (the file's, or area-weighted smooth normals where it has none or a degenerate one), UVs and a
// validated triangle index list (generated 0..n-1 when the primitive is not indexed).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "scene/accessor_reader.h"

namespace isd::scene {

struct PrimitiveGeometry {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;  // empty when there is no TEXCOORD_0
  std::vector<uint32_t> indices;
};

// `what` names the primitive in messages ("mesh 2 'Body' primitive 0"). A primitive without
// POSITION is skipped with a warning (empty result). Throws isd::Error(kBadScene) for NaN/Inf
// positions, an index past the vertex count, attribute counts that disagree, or an index count
// that is not a multiple of 3.
PrimitiveGeometry readPrimitive(const AccessorReader& accessors, const tinygltf::Primitive& primitive,
                                const std::string& what, const std::string& source,
                                std::vector<std::string>& warnings);

// Per-vertex sums of the adjacent faces' (unnormalized, hence area-weighted) normals, normalized.
std::vector<glm::vec3> computeSmoothNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<uint32_t>& indices);

}  // namespace isd::scene
