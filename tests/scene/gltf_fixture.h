// Building small glTF documents in tests: a JSON document plus one binary buffer, written out as
// .gltf + .bin, as .gltf with a base64 data URI, or as .glb. Each test starts from a valid file
// and breaks exactly one thing, so a refused file is refused for the reason under test.
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace isd::test {

constexpr int kUnsignedByte = 5121;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kFloat = 5126;

class GltfFixture {
 public:
  nlohmann::json doc;
  std::vector<uint8_t> bin;

  GltfFixture() {
    doc["asset"] = {{"version", "2.0"}};
    doc["scene"] = 0;
    doc["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array()}}});
  }

  // Appends raw bytes (4-byte aligned) as a new bufferView; returns the view index.
  int addView(const void* data, size_t size, size_t stride = 0) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    const size_t offset = bin.size();
    bin.resize(offset + size);
    std::memcpy(bin.data() + offset, data, size);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (stride != 0) view["byteStride"] = stride;
    doc["bufferViews"].push_back(view);
    return static_cast<int>(doc["bufferViews"].size()) - 1;
  }

  int addAccessor(int view, int component_type, size_t count, const char* type, bool normalized = false) {
    nlohmann::json accessor = {{"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}};
    if (normalized) accessor["normalized"] = true;
    doc["accessors"].push_back(accessor);
    return static_cast<int>(doc["accessors"].size()) - 1;
  }

  int addVec3(const std::vector<glm::vec3>& values) {
    return addAccessor(addView(values.data(), values.size() * sizeof(glm::vec3)), kFloat, values.size(), "VEC3");
  }
  int addVec2(const std::vector<glm::vec2>& values) {
    return addAccessor(addView(values.data(), values.size() * sizeof(glm::vec2)), kFloat, values.size(), "VEC2");
  }
  template <typename T>
  int addScalars(const std::vector<T>& values, int component_type, const char* type = "SCALAR", bool normalized = false) {
    const size_t components = std::string(type) == "VEC2" ? 2 : 1;
    return addAccessor(addView(values.data(), values.size() * sizeof(T)), component_type, values.size() / components,
                       type, normalized);
  }

  // A mesh with one TRIANGLES primitive; `attributes` maps names to accessor indices.
  int addMesh(const nlohmann::json& attributes, int indices = -1, int material = -1, const std::string& name = "") {
    nlohmann::json primitive = {{"attributes", attributes}};
    if (indices >= 0) primitive["indices"] = indices;
    if (material >= 0) primitive["material"] = material;
    nlohmann::json mesh = {{"primitives", nlohmann::json::array({primitive})}};
    if (!name.empty()) mesh["name"] = name;
    doc["meshes"].push_back(mesh);
    return static_cast<int>(doc["meshes"].size()) - 1;
  }

  // Adds a node; root nodes are listed in scene 0.
  int addNode(nlohmann::json node, bool root = true) {
    doc["nodes"].push_back(std::move(node));
    const int index = static_cast<int>(doc["nodes"].size()) - 1;
    if (root) doc["scenes"][0]["nodes"].push_back(index);
    return index;
  }

  // One counter-clockwise triangle in the z = 0 plane facing +Z, with normals and u16 indices,
  // drawn by one root node; returns the mesh index.
  int addStandardTriangle() {
    const int positions = addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int normals = addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    const int indices = addScalars<uint16_t>({0, 1, 2, 0}, kUnsignedShort);  // 4th value is padding
    doc["accessors"][indices]["count"] = 3;
    const int mesh = addMesh({{"POSITION", positions}, {"NORMAL", normals}}, indices);
    addNode({{"mesh", mesh}});
    return mesh;
  }

  nlohmann::json withBuffer(const nlohmann::json& buffer) const {
    nlohmann::json out = doc;
    out["buffers"] = nlohmann::json::array({buffer});
    return out;
  }

  void writeGltfWithBin(const std::filesystem::path& gltf_path, const std::string& bin_name = "buffers.bin") const {
    writeFile(gltf_path.parent_path() / bin_name, bin);
    writeText(gltf_path, withBuffer({{"byteLength", bin.size()}, {"uri", bin_name}}).dump());
  }

  std::string dataUri() const { return "data:application/octet-stream;base64," + base64(bin); }

  void writeGltfWithDataUri(const std::filesystem::path& path) const {
    writeText(path, withBuffer({{"byteLength", bin.size()}, {"uri", dataUri()}}).dump());
  }

  std::vector<uint8_t> glb() const {
    std::string json = withBuffer({{"byteLength", bin.size()}}).dump();
    while (json.size() % 4 != 0) json.push_back(' ');
    std::vector<uint8_t> payload = bin;
    while (payload.size() % 4 != 0) payload.push_back(0);
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) { for (int s = 0; s < 32; s += 8) out.push_back(static_cast<uint8_t>(v >> s)); };
    u32(0x46546C67);
    u32(2);
    u32(static_cast<uint32_t>(12 + 8 + json.size() + 8 + payload.size()));
    u32(static_cast<uint32_t>(json.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    u32(static_cast<uint32_t>(payload.size()));
    u32(0x004E4942);
    out.insert(out.end(), payload.begin(), payload.end());
    return out;
  }

  void writeGlb(const std::filesystem::path& path) const { writeFile(path, glb()); }

  static void writeFile(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  static void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }

  static std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
      const uint32_t chunk = uint32_t{bytes[i]} << 16 | (i + 1 < bytes.size() ? uint32_t{bytes[i + 1]} << 8 : 0) |
                             (i + 2 < bytes.size() ? uint32_t{bytes[i + 2]} : 0);
      out.push_back(kAlphabet[chunk >> 18 & 63]);
      out.push_back(kAlphabet[chunk >> 12 & 63]);
      out.push_back(i + 1 < bytes.size() ? kAlphabet[chunk >> 6 & 63] : '=');
      out.push_back(i + 2 < bytes.size() ? kAlphabet[chunk & 63] : '=');
    }
    return out;
  }
};

}  // namespace isd::test
