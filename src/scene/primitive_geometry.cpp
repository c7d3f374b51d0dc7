#include "scene/primitive_geometry.h"

#include <cmath>
#include <numeric>

#include "core/error.h"

namespace isd::scene {
namespace {

int attributeAccessor(const tinygltf::Primitive& primitive, const char* name) {
  auto found = primitive.attributes.find(name);
  return found == primitive.attributes.end() ? -1 : found->second;
}

bool isUsableNormal(const glm::vec3& normal) {
  const float length = glm::length(normal);
  return std::isfinite(length) && length > 1e-12f;
}

}  // namespace

std::vector<glm::vec3> computeSmoothNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<uint32_t>& indices) {
  std::vector<glm::vec3> sums(positions.size(), glm::vec3(0.0f));
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const glm::vec3& a = positions[indices[i]];
    // |cross| is twice the triangle's area: larger faces weigh more.
    const glm::vec3 face = glm::cross(positions[indices[i + 1]] - a, positions[indices[i + 2]] - a);
    for (int corner = 0; corner < 3; ++corner) sums[indices[i + corner]] += face;
  }
  for (glm::vec3& normal : sums)
    normal = isUsableNormal(normal) ? glm::normalize(normal) : glm::vec3(0.0f, 1.0f, 0.0f);
  return sums;
}

PrimitiveGeometry readPrimitive(const AccessorReader& accessors, const tinygltf::Primitive& primitive,
                                const std::string& what, const std::string& source,
                                std::vector<std::string>& warnings) {
  auto fail = [&](const std::string& why) {
    throw Error(ExitCode::kBadScene, "'" + source + "': " + what + " " + why);
  };
  PrimitiveGeometry geometry;
  const int position_accessor = attributeAccessor(primitive, "POSITION");
  if (position_accessor < 0) {
    warnings.push_back("'" + source + "': " + what + " has no POSITION; skipped");
    return geometry;
  }
  geometry.positions = accessors.readVec3(position_accessor, what + " POSITION");
  const size_t vertex_count = geometry.positions.size();
  for (size_t i = 0; i < vertex_count; ++i) {
    const glm::vec3& p = geometry.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      fail("has a NaN/Inf POSITION at vertex " + std::to_string(i));
  }

  if (primitive.indices >= 0) {
    geometry.indices = accessors.readIndices(primitive.indices, what + " indices");
    for (size_t i = 0; i < geometry.indices.size(); ++i)
      if (geometry.indices[i] >= vertex_count)
        fail("has index " + std::to_string(geometry.indices[i]) + " (at position " + std::to_string(i) +
             ") pointing past its " + std::to_string(vertex_count) + " vertices");
  } else {
    if (vertex_count > UINT32_MAX) fail("has too many vertices for 32-bit indices");
    geometry.indices.resize(vertex_count);
    std::iota(geometry.indices.begin(), geometry.indices.end(), 0u);
  }
  if (geometry.indices.size() % 3 != 0)
    fail("has " + std::to_string(geometry.indices.size()) + " indices, not a multiple of 3 (TRIANGLES)");

  const int normal_accessor = attributeAccessor(primitive, "NORMAL");
  if (normal_accessor >= 0) {
    geometry.normals = accessors.readVec3(normal_accessor, what + " NORMAL");
    if (geometry.normals.size() != vertex_count)
      fail("has " + std::to_string(geometry.normals.size()) + " normals for " + std::to_string(vertex_count) + " vertices");
    // Zero or NaN normals in a file fall back to the computed smooth normal at that vertex.
    std::vector<glm::vec3> computed;
    for (size_t i = 0; i < vertex_count; ++i) {
      if (isUsableNormal(geometry.normals[i])) continue;
      if (computed.empty()) computed = computeSmoothNormals(geometry.positions, geometry.indices);
      geometry.normals[i] = computed[i];
    }
  } else {
    geometry.normals = computeSmoothNormals(geometry.positions, geometry.indices);
  }

  const int uv_accessor = attributeAccessor(primitive, "TEXCOORD_0");
  if (uv_accessor >= 0) {
    geometry.uvs = accessors.readTexcoord(uv_accessor, what + " TEXCOORD_0");
    if (geometry.uvs.size() != vertex_count)
      fail("has " + std::to_string(geometry.uvs.size()) + " TEXCOORD_0 values for " + std::to_string(vertex_count) +
           " vertices");
    for (glm::vec2& uv : geometry.uvs)
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) fail("has a NaN/Inf TEXCOORD_0");
  }
  return geometry;
}

}  // namespace isd::scene
