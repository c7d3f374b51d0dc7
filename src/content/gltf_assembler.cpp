#include "gltf_assembler.h"

#include <cstring>

namespace isd::content {
namespace {

constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

void appendU32(std::vector<uint8_t>& out, uint32_t value) {
  // GLB is little-endian; write byte by byte so the host order does not matter.
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

}  // namespace

GltfAssembler::GltfAssembler() {
  document_["asset"] = {{"version", "2.0"}, {"generator", "isd make-assets (default scene)"}};
  document_["scene"] = 0;
  document_["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array()}}});
  for (const char* key : {"nodes", "meshes", "materials", "accessors", "bufferViews", "cameras"})
    document_[key] = nlohmann::json::array();
}

int GltfAssembler::addMaterial(const std::string& name, const glm::vec3& base_color, float metallic,
                               float roughness) {
  document_["materials"].push_back(
      {{"name", name},
       {"pbrMetallicRoughness",
        {{"baseColorFactor", {base_color.r, base_color.g, base_color.b, 1.0f}},
         {"metallicFactor", metallic},
         {"roughnessFactor", roughness}}}});
  return static_cast<int>(document_["materials"].size()) - 1;
}

int GltfAssembler::addAccessor(const void* data, size_t element_bytes, size_t count,
                               int component_type, const char* type, int target,
                               const nlohmann::json& min_max) {
  // Every view starts 4-byte aligned, which all our component types need.
  while (binary_.size() % 4 != 0) binary_.push_back(0);
  const size_t offset = binary_.size();
  const size_t length = element_bytes * count;
  binary_.resize(offset + length);
  std::memcpy(binary_.data() + offset, data, length);
  document_["bufferViews"].push_back(
      {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}, {"target", target}});
  nlohmann::json accessor = {{"bufferView", document_["bufferViews"].size() - 1},
                             {"componentType", component_type},
                             {"count", count},
                             {"type", type}};
  if (!min_max.is_null()) accessor.update(min_max);
  document_["accessors"].push_back(accessor);
  return static_cast<int>(document_["accessors"].size()) - 1;
}

int GltfAssembler::addMesh(const std::string& name, const MeshData& mesh, int material) {
  // glTF requires min and max on POSITION accessors.
  glm::vec3 low(mesh.positions.front()), high(mesh.positions.front());
  for (const glm::vec3& p : mesh.positions) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  const nlohmann::json bounds = {{"min", {low.x, low.y, low.z}}, {"max", {high.x, high.y, high.z}}};
  const int position = addAccessor(mesh.positions.data(), sizeof(glm::vec3), mesh.positions.size(),
                                   kFloat, "VEC3", kArrayBuffer, bounds);
  const int normal = addAccessor(mesh.normals.data(), sizeof(glm::vec3), mesh.normals.size(), kFloat,
                                 "VEC3", kArrayBuffer);
  const int uv = addAccessor(mesh.uvs.data(), sizeof(glm::vec2), mesh.uvs.size(), kFloat, "VEC2",
                             kArrayBuffer);
  const int indices = addAccessor(mesh.indices.data(), sizeof(uint32_t), mesh.indices.size(),
                                  kUnsignedInt, "SCALAR", kElementArrayBuffer);
  document_["meshes"].push_back(
      {{"name", name},
       {"primitives",
        {{{"attributes", {{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}}},
          {"indices", indices},
          {"material", material},
          {"mode", 4}}}}});
  return static_cast<int>(document_["meshes"].size()) - 1;
}

int GltfAssembler::addNode(const std::string& name, int mesh, const glm::vec3& translation,
                           const glm::quat& rotation, const glm::vec3& scale) {
  nlohmann::json node = {{"name", name},
                         {"translation", {translation.x, translation.y, translation.z}},
                         // glTF stores quaternions as (x, y, z, w).
                         {"rotation", {rotation.x, rotation.y, rotation.z, rotation.w}},
                         {"scale", {scale.x, scale.y, scale.z}}};
  if (mesh >= 0) node["mesh"] = mesh;
  document_["nodes"].push_back(node);
  const int index = static_cast<int>(document_["nodes"].size()) - 1;
  document_["scenes"][0]["nodes"].push_back(index);
  return index;
}

void GltfAssembler::addLookAtCamera(const std::string& name, const glm::vec3& eye,
                                    const glm::vec3& target, float yfov_degrees, float znear,
                                    float zfar) {
  document_["cameras"].push_back(
      {{"name", name},
       {"type", "perspective"},
       {"perspective", {{"yfov", glm::radians(yfov_degrees)}, {"znear", znear}, {"zfar", zfar}}}});
  // A glTF camera looks down its local -Z with +Y up: the node's rotation has columns
  // (right, up, -forward).
  const glm::vec3 forward = glm::normalize(target - eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  const glm::vec3 up = glm::cross(right, forward);
  const glm::quat rotation = glm::quat_cast(glm::mat3(right, up, -forward));
  const int node = addNode(name, -1, eye, glm::normalize(rotation));
  document_["nodes"][node]["camera"] = document_["cameras"].size() - 1;
}

std::vector<uint8_t> GltfAssembler::packGlb() const {
  nlohmann::json document = document_;
  std::vector<uint8_t> binary = binary_;
  while (binary.size() % 4 != 0) binary.push_back(0);
  document["buffers"] = nlohmann::json::array({{{"byteLength", binary_.size()}}});
  // glTF forbids empty top-level arrays.
  for (const char* key : {"nodes", "meshes", "materials", "accessors", "bufferViews", "cameras"})
    if (document[key].empty()) document.erase(key);
  std::string json_text = document.dump();
  while (json_text.size() % 4 != 0) json_text.push_back(' ');

  std::vector<uint8_t> glb;
  const size_t total = 12 + 8 + json_text.size() + 8 + binary.size();
  glb.reserve(total);
  appendU32(glb, kGlbMagic);
  appendU32(glb, 2);
  appendU32(glb, static_cast<uint32_t>(total));
  appendU32(glb, static_cast<uint32_t>(json_text.size()));
  appendU32(glb, kJsonChunk);
  glb.insert(glb.end(), json_text.begin(), json_text.end());
  appendU32(glb, static_cast<uint32_t>(binary.size()));
  appendU32(glb, kBinChunk);
  glb.insert(glb.end(), binary.begin(), binary.end());
  return glb;
}

}  // namespace isd::content
