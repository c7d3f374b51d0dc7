#include "scene/scene_builder.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "scene/accessor_reader.h"
#include "scene/primitive_geometry.h"
#include "scene/scene_limits.h"

namespace isd::scene {
namespace {

bool allFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

bool allFinite(const glm::mat4& matrix) {
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row)
      if (!std::isfinite(matrix[column][row])) return false;
  return true;
}

class SceneBuilder {
 public:
  SceneBuilder(const tinygltf::Model& model, const std::map<int, Texture>& decoded_images,
               const std::string& source)
      : model_(model), decoded_images_(decoded_images), source_(source), accessors_(model, source) {
    scene_.source = source;
  }

  Scene build() {
    buildMaterials();
    std::vector<int> roots = rootNodes();
    node_reached_.assign(model_.nodes.size(), false);
    for (int root : roots) visitNode(root, glm::mat4(1.0f), 0);
    std::sort(cameras_by_node_.begin(), cameras_by_node_.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [node, camera] : cameras_by_node_) scene_.cameras.push_back(std::move(camera));
    if (scene_.indices.empty()) fail("it has no triangles to draw");
    if (default_material_ < 0 && scene_.materials.empty()) addDefaultMaterial();
    computeBoundingBox();
    return std::move(scene_);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(ExitCode::kBadScene, "'" + source_ + "': " + why);
  }

  std::string nodeName(int index) const {
    const std::string& name = model_.nodes[static_cast<size_t>(index)].name;
    return "node " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
  }

  void buildMaterials() {
    std::map<int, int> texture_for_image;
    for (size_t i = 0; i < model_.materials.size(); ++i) {
      const tinygltf::Material& source = model_.materials[i];
      const auto& pbr = source.pbrMetallicRoughness;
      Material material;
      material.name = source.name.empty() ? "material " + std::to_string(i) : source.name;
      if (pbr.baseColorFactor.size() != 4 || !allFinite(pbr.baseColorFactor))
        fail("material " + std::to_string(i) + " has an invalid baseColorFactor");
      material.base_color = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2],
                                      pbr.baseColorFactor[3]);
      if (!std::isfinite(pbr.metallicFactor) || !std::isfinite(pbr.roughnessFactor))
        fail("material " + std::to_string(i) + " has a non-finite metallic or roughness factor");
      material.metallic = static_cast<float>(std::clamp(pbr.metallicFactor, 0.0, 1.0));
      material.roughness = static_cast<float>(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
      material.double_sided = source.doubleSided;
      const int texture = pbr.baseColorTexture.index;
      if (texture >= 0) {
        // Indices were range-checked before loading (gltf_precheck); the image may still lack a
        // source (e.g. only an extension's), in which case the factor alone is used.
        const int image = model_.textures.at(static_cast<size_t>(texture)).source;
        auto decoded = decoded_images_.find(image);
        if (image >= 0 && decoded != decoded_images_.end()) {
          auto [slot, inserted] = texture_for_image.try_emplace(image, static_cast<int>(scene_.textures.size()));
          if (inserted) scene_.textures.push_back(decoded->second);
          material.base_color_texture = slot->second;
        } else {
          scene_.warnings.push_back("'" + source_ + "': " + material.name +
                                    "'s base colour texture has no image isd can read; using the factor only");
        }
        if (pbr.baseColorTexture.texCoord != 0)
          scene_.warnings.push_back("'" + source_ + "': " + material.name +
                                    "'s base colour texture uses TEXCOORD_" +
                                    std::to_string(pbr.baseColorTexture.texCoord) + "; isd reads TEXCOORD_0");
      }
      scene_.materials.push_back(std::move(material));
    }
  }

  int addDefaultMaterial() {
    Material material;  // glTF's defaults: white, metallic 1, roughness 1
    material.name = "default";
    default_material_ = static_cast<int>(scene_.materials.size());
    scene_.materials.push_back(material);
    return default_material_;
  }

  std::vector<int> rootNodes() const {
    if (model_.defaultScene >= static_cast<int>(model_.scenes.size()))
      fail("the default scene " + std::to_string(model_.defaultScene) + " does not exist");
    if (!model_.scenes.empty()) {
      const size_t chosen = model_.defaultScene >= 0 ? static_cast<size_t>(model_.defaultScene) : 0;
      return model_.scenes[chosen].nodes;
    }
    // No scenes at all: draw every node that is nobody's child.
    std::vector<bool> is_child(model_.nodes.size(), false);
    for (const auto& node : model_.nodes)
      for (int child : node.children)
        if (child >= 0 && static_cast<size_t>(child) < is_child.size()) is_child[static_cast<size_t>(child)] = true;
    std::vector<int> roots;
    for (size_t i = 0; i < is_child.size(); ++i)
      if (!is_child[i]) roots.push_back(static_cast<int>(i));
    return roots;
  }

  glm::mat4 localTransform(int index) const {
    const tinygltf::Node& node = model_.nodes[static_cast<size_t>(index)];
    if (!node.matrix.empty()) {
      if (node.matrix.size() != 16 || !allFinite(node.matrix))
        fail(nodeName(index) + " has an invalid or non-finite matrix");
      glm::dmat4 matrix = glm::make_mat4(node.matrix.data());  // glTF matrices are column-major
      return glm::mat4(matrix);
    }
    if ((!node.translation.empty() && (node.translation.size() != 3 || !allFinite(node.translation))) ||
        (!node.rotation.empty() && (node.rotation.size() != 4 || !allFinite(node.rotation))) ||
        (!node.scale.empty() && (node.scale.size() != 3 || !allFinite(node.scale))))
      fail(nodeName(index) + " has an invalid or non-finite translation, rotation or scale");
    glm::mat4 transform(1.0f);
    if (!node.translation.empty())
      transform = glm::translate(transform, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (!node.rotation.empty()) {
      // glTF stores (x, y, z, w); glm::quat's constructor takes w first.
      glm::quat rotation(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                         static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
      if (glm::length(rotation) < 1e-6f) fail(nodeName(index) + " has a zero rotation quaternion");
      transform *= glm::mat4_cast(glm::normalize(rotation));
    }
    if (!node.scale.empty())
      transform = glm::scale(transform, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    return transform;
  }

  void visitNode(int index, const glm::mat4& parent, int depth) {
    if (index < 0 || static_cast<size_t>(index) >= model_.nodes.size())
      fail("node " + std::to_string(index) + " is referenced but does not exist");
    if (node_reached_[static_cast<size_t>(index)])
      fail(nodeName(index) + " is reached twice in the hierarchy (a cycle or a shared child)");
    if (depth > kMaxNodeDepth) fail("the node hierarchy is deeper than " + std::to_string(kMaxNodeDepth));
    node_reached_[static_cast<size_t>(index)] = true;

    const glm::mat4 world = parent * localTransform(index);
    if (!allFinite(world)) fail(nodeName(index) + " has a non-finite world transform");
    const tinygltf::Node& node = model_.nodes[static_cast<size_t>(index)];
    if (node.mesh >= 0) addMesh(index, node.mesh, world);
    if (node.camera >= 0) addCamera(index, node.camera, world);
    for (int child : node.children) visitNode(child, world, depth + 1);
  }

  void addCamera(int node, int camera_index, const glm::mat4& world) {
    if (static_cast<size_t>(camera_index) >= model_.cameras.size())
      fail(nodeName(node) + " uses camera " + std::to_string(camera_index) + ", which does not exist");
    const tinygltf::Camera& source = model_.cameras[static_cast<size_t>(camera_index)];
    if (source.type != "perspective") {
      scene_.warnings.push_back("'" + source_ + "': camera " + std::to_string(camera_index) + " on " +
                                nodeName(node) + " is " + source.type + ", not perspective; skipped");
      return;
    }
    const double yfov_degrees = source.perspective.yfov * 180.0 / 3.14159265358979323846;
    if (!std::isfinite(yfov_degrees) || yfov_degrees <= 0.0 || yfov_degrees >= 180.0)
      fail("camera " + std::to_string(camera_index) + " has an invalid yfov");
    Camera camera;
    camera.name = source.name.empty() ? "camera " + std::to_string(camera_index) : source.name;
    camera.eye = glm::vec3(world[3]);
    // A glTF camera looks down its local -Z with +Y up; scale in the transform is irrelevant.
    const glm::vec3 forward = -glm::vec3(world[2]);
    const glm::vec3 up = glm::vec3(world[1]);
    if (glm::length(forward) < 1e-12f || glm::length(up) < 1e-12f)
      fail("camera " + std::to_string(camera_index) + " on " + nodeName(node) + " has a degenerate transform");
    camera.target = camera.eye + glm::normalize(forward);
    camera.up = glm::normalize(up);
    camera.yfov_degrees = static_cast<float>(yfov_degrees);
    cameras_by_node_.emplace_back(node, std::move(camera));
  }

  void addMesh(int node, int mesh_index, const glm::mat4& world) {
    if (static_cast<size_t>(mesh_index) >= model_.meshes.size())
      fail(nodeName(node) + " uses mesh " + std::to_string(mesh_index) + ", which does not exist");
    const tinygltf::Mesh& mesh = model_.meshes[static_cast<size_t>(mesh_index)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string what = "mesh " + std::to_string(mesh_index) + (mesh.name.empty() ? "" : " '" + mesh.name + "'") +
                               " primitive " + std::to_string(p);
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      if (primitive.mode != TINYGLTF_MODE_TRIANGLES) {
        scene_.warnings.push_back("'" + source_ + "': " + what + " has mode " + std::to_string(primitive.mode) +
                                  " (not TRIANGLES); skipped");
        continue;
      }
      PrimitiveGeometry geometry = readPrimitive(accessors_, primitive, what, source_, scene_.warnings);
      if (geometry.indices.empty()) continue;
      appendPrimitive(std::move(geometry), primitive.material, world, what);
    }
  }

  void appendPrimitive(PrimitiveGeometry geometry, int material, const glm::mat4& world, const std::string& what) {
    if (scene_.vertices.size() + geometry.positions.size() > kMaxSceneVertices ||
        scene_.indices.size() / 3 + geometry.indices.size() / 3 > kMaxSceneTriangles)
      fail("the scene exceeds the limit of " + std::to_string(kMaxSceneVertices) + " vertices or " +
           std::to_string(kMaxSceneTriangles) + " triangles (at " + what + ")");
    if (material >= static_cast<int>(model_.materials.size()))
      fail(what + " uses material " + std::to_string(material) + ", which does not exist");
    const uint32_t material_index =
        static_cast<uint32_t>(material >= 0 ? material : (default_material_ >= 0 ? default_material_ : addDefaultMaterial()));

    const glm::mat3 linear(world);
    const float determinant = glm::determinant(linear);
    if (!(std::abs(determinant) > 0.0f)) {
      scene_.warnings.push_back("'" + source_ + "': " + what + " has a singular (zero-scale) transform; skipped");
      return;
    }
    const glm::mat3 normal_matrix = glm::inverseTranspose(linear);
    const uint32_t surface_id = ++scene_.surface_count;
    const uint32_t base = static_cast<uint32_t>(scene_.vertices.size());
    for (size_t i = 0; i < geometry.positions.size(); ++i) {
      Vertex vertex;
      vertex.position = glm::vec3(world * glm::vec4(geometry.positions[i], 1.0f));
      if (!std::isfinite(vertex.position.x) || !std::isfinite(vertex.position.y) || !std::isfinite(vertex.position.z))
        fail(what + ": vertex " + std::to_string(i) + " is non-finite after its node's transform");
      const glm::vec3 normal = normal_matrix * geometry.normals[i];
      const float length = glm::length(normal);
      vertex.normal = length > 0.0f && std::isfinite(length) ? normal / length : glm::vec3(0.0f, 1.0f, 0.0f);
      vertex.uv = geometry.uvs.empty() ? glm::vec2(0.0f) : geometry.uvs[i];
      vertex.material = material_index;
      vertex.surface_id = surface_id;
      scene_.vertices.push_back(vertex);
    }
    // A mirroring transform (negative determinant) turns counter-clockwise into clockwise.
    const bool flip = determinant < 0.0f;
    for (size_t i = 0; i < geometry.indices.size(); i += 3) {
      scene_.indices.push_back(base + geometry.indices[i]);
      scene_.indices.push_back(base + geometry.indices[i + (flip ? 2 : 1)]);
      scene_.indices.push_back(base + geometry.indices[i + (flip ? 1 : 2)]);
    }
  }

  void computeBoundingBox() {
    scene_.bbox_min = scene_.bbox_max = scene_.vertices.front().position;
    for (const Vertex& vertex : scene_.vertices) {
      scene_.bbox_min = glm::min(scene_.bbox_min, vertex.position);
      scene_.bbox_max = glm::max(scene_.bbox_max, vertex.position);
    }
  }

  const tinygltf::Model& model_;
  const std::map<int, Texture>& decoded_images_;
  const std::string& source_;
  AccessorReader accessors_;
  Scene scene_;
  std::vector<bool> node_reached_;
  std::vector<std::pair<int, Camera>> cameras_by_node_;
  int default_material_ = -1;
};

}  // namespace

Scene buildScene(const tinygltf::Model& model, const std::map<int, Texture>& decoded_images,
                 const std::string& source) {
  return SceneBuilder(model, decoded_images, source).build();
}

}  // namespace isd::scene
