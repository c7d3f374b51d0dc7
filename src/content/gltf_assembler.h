// Building a glTF 2.0 document and its binary buffer side by side, then packing both as GLB.
// Only what the default scene needs: meshes of MeshData, factor-only PBR materials, nodes and
// perspective cameras.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "mesh_builder.h"

namespace isd::content {

class GltfAssembler {
 public:
  GltfAssembler();

  int addMaterial(const std::string& name, const glm::vec3& base_color, float metallic, float roughness);
  int addMesh(const std::string& name, const MeshData& mesh, int material);
  // A node drawing `mesh` (or -1 for none) with a TRS transform; returns its index. Nodes are
  // added to the single scene as roots.
  int addNode(const std::string& name, int mesh, const glm::vec3& translation,
              const glm::quat& rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f),
              const glm::vec3& scale = glm::vec3(1.0f));
  // A perspective camera (aspect ratio left to the renderer) on a node looking from `eye` at
  // `target` with +Y up.
  void addLookAtCamera(const std::string& name, const glm::vec3& eye, const glm::vec3& target,
                       float yfov_degrees, float znear, float zfar);

  // GLB 2.0: 12-byte header, JSON chunk padded with spaces, BIN chunk padded with zeros, both to
  // 4-byte multiples as the spec requires.
  std::vector<uint8_t> packGlb() const;

 private:
  int addAccessor(const void* data, size_t element_bytes, size_t count, int component_type,
                  const char* type, int target, const nlohmann::json& min_max = nullptr);

  nlohmann::json document_;
  std::vector<uint8_t> binary_;
};

}  // namespace isd::content
