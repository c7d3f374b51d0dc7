// The glTF loader on small valid files the tests write: every container form, transforms,
// winding, normals, index and texcoord types, materials, textures, cameras, skipped primitives.
#include <cmath>

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include "io/temp_dir.h"
#include "scene/gltf_fixture.h"
#include "scene/gltf_loader.h"

namespace {

using isd::scene::loadGltfFile;
using isd::test::GltfFixture;
using isd::test::kFloat;
using isd::test::kUnsignedByte;
using isd::test::kUnsignedInt;
using isd::test::kUnsignedShort;
using isd::test::TempDir;

constexpr float kExact = 1e-6f;  // float math on small exact inputs

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = kExact) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// Geometric normal of triangle t in index order (counter-clockwise = front).
glm::vec3 windingNormal(const isd::scene::Scene& scene, size_t t) {
  const glm::vec3& a = scene.vertices[scene.indices[3 * t]].position;
  const glm::vec3& b = scene.vertices[scene.indices[3 * t + 1]].position;
  const glm::vec3& c = scene.vertices[scene.indices[3 * t + 2]].position;
  return glm::normalize(glm::cross(b - a, c - a));
}

TEST(GltfLoader, TriangleFromExternalBinDataUriAndGlbAgree) {
  TempDir dir;
  GltfFixture fixture;
  fixture.addStandardTriangle();
  fixture.writeGltfWithBin(dir / "external.gltf");
  fixture.writeGltfWithDataUri(dir / "embedded.gltf");
  fixture.writeGlb(dir / "binary.glb");

  const auto external = loadGltfFile(dir / "external.gltf");
  ASSERT_EQ(external.triangleCount(), 1u);
  ASSERT_EQ(external.vertices.size(), 3u);
  expectVec3Near(external.vertices[1].position, {1, 0, 0});
  expectVec3Near(external.vertices[2].normal, {0, 0, 1});
  EXPECT_EQ(external.surface_count, 1u);
  EXPECT_EQ(external.vertices[0].surface_id, 1u);
  expectVec3Near(external.bbox_min, {0, 0, 0});
  expectVec3Near(external.bbox_max, {1, 1, 0});
  // No material in the file: glTF's default material is appended.
  ASSERT_EQ(external.materials.size(), 1u);
  EXPECT_EQ(external.materials[0].metallic, 1.0f);
  EXPECT_EQ(external.materials[0].roughness, 1.0f);
  EXPECT_EQ(external.vertices[0].material, 0u);
  EXPECT_TRUE(external.warnings.empty());

  for (const char* other : {"embedded.gltf", "binary.glb"}) {
    const auto scene = loadGltfFile(dir / other);
    ASSERT_EQ(scene.vertices.size(), external.vertices.size()) << other;
    for (size_t i = 0; i < scene.vertices.size(); ++i) {
      EXPECT_EQ(scene.vertices[i].position, external.vertices[i].position) << other;
      EXPECT_EQ(scene.vertices[i].normal, external.vertices[i].normal) << other;
    }
    EXPECT_EQ(scene.indices, external.indices) << other;
  }
}

TEST(GltfLoader, LoadsFromMemoryWithBaseDirForExternalBuffers) {
  TempDir dir;
  GltfFixture fixture;
  fixture.addStandardTriangle();
  fixture.writeGltfWithBin(dir / "scene.gltf");
  const std::vector<uint8_t> bytes = isd::test::readBytesFile(dir / "scene.gltf");
  const auto scene = isd::scene::loadGltfFromMemory(bytes, dir.path(), "in-memory scene");
  EXPECT_EQ(scene.source, "in-memory scene");
  EXPECT_EQ(scene.triangleCount(), 1u);
}

TEST(GltfLoader, NodeHierarchyAppliesTrsAndMatrixTransforms) {
  TempDir dir;
  GltfFixture fixture;
  const int mesh = fixture.addStandardTriangle();
  fixture.doc["nodes"][0].erase("mesh");  // the standard root no longer draws
  // Child: 90 degrees about +Y as a column-major matrix: x -> -z, z -> x.
  const nlohmann::json rotation_matrix = {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1};
  const int child = fixture.addNode({{"mesh", mesh}, {"matrix", rotation_matrix}}, false);
  // Parent: translate (1, 2, 3), scale 2 (T * R * S order, R identity).
  fixture.addNode({{"translation", {1, 2, 3}}, {"scale", {2, 2, 2}}, {"children", {child}}});
  fixture.writeGlb(dir / "hierarchy.glb");
  const auto scene = loadGltfFile(dir / "hierarchy.glb");
  ASSERT_EQ(scene.vertices.size(), 3u);
  // (1,0,0) -> rotated (0,0,-1) -> scaled (0,0,-2) -> translated (1,2,1).
  expectVec3Near(scene.vertices[1].position, {1, 2, 1});
  // (0,1,0) -> (0,1,0) -> (0,2,0) -> (1,4,3).
  expectVec3Near(scene.vertices[2].position, {1, 4, 3});
  expectVec3Near(scene.vertices[0].normal, {1, 0, 0});  // +Z rotated to +X, unit length
}

TEST(GltfLoader, RotationQuaternionIsXyzw) {
  TempDir dir;
  GltfFixture fixture;
  fixture.addStandardTriangle();
  // 90 degrees about +Z: (x, y, z, w) = (0, 0, sin 45, cos 45); (1,0,0) -> (0,1,0).
  const float s = std::sqrt(0.5f);
  fixture.doc["nodes"][0]["rotation"] = {0, 0, s, s};
  fixture.writeGlb(dir / "rotated.glb");
  const auto scene = loadGltfFile(dir / "rotated.glb");
  expectVec3Near(scene.vertices[1].position, {0, 1, 0});
}

TEST(GltfLoader, MirroringTransformFlipsWindingToStayFrontFacing) {
  TempDir dir;
  GltfFixture fixture;
  fixture.addStandardTriangle();
  fixture.doc["nodes"][0]["scale"] = {-1, 1, 1};
  fixture.writeGlb(dir / "mirrored.glb");
  const auto scene = loadGltfFile(dir / "mirrored.glb");
  ASSERT_EQ(scene.triangleCount(), 1u);
  // The normal (0,0,1) survives a mirror in x; the index order must still wind around it.
  expectVec3Near(scene.vertices[0].normal, {0, 0, 1});
  expectVec3Near(windingNormal(scene, 0), {0, 0, 1});
}

// glTF's doubleSided defaults to false (back faces culled); the material's flag is kept.
TEST(GltfLoader, DoubleSidedIsReadAndDefaultsToFalse) {
  TempDir dir;
  GltfFixture fixture;
  fixture.addStandardTriangle();
  fixture.doc["materials"] = nlohmann::json::array({{{"name", "one-sided"}}, {{"name", "two-sided"}, {"doubleSided", true}}});
  fixture.doc["meshes"][0]["primitives"].push_back(fixture.doc["meshes"][0]["primitives"][0]);
  fixture.doc["meshes"][0]["primitives"][0]["material"] = 0;
  fixture.doc["meshes"][0]["primitives"][1]["material"] = 1;
  fixture.writeGlb(dir / "sides.glb");
  const auto scene = loadGltfFile(dir / "sides.glb");
  ASSERT_GE(scene.materials.size(), 2u);
  EXPECT_FALSE(scene.materials[0].double_sided);
  EXPECT_TRUE(scene.materials[1].double_sided);
  // A primitive without a material gets glTF's default material, which is one-sided.
  GltfFixture bare;
  bare.addStandardTriangle();
  bare.writeGlb(dir / "bare.glb");
  const auto bare_scene = loadGltfFile(dir / "bare.glb");
  ASSERT_FALSE(bare_scene.materials.empty());
  EXPECT_FALSE(bare_scene.materials.back().double_sided);
}

TEST(GltfLoader, NormalsTransformByInverseTranspose) {
  TempDir dir;
  GltfFixture fixture;
  // A triangle in the plane x + y = 1, normal (1,1,0)/sqrt2; the node stretches y by 4.
  const int positions = fixture.addVec3({{1, 0, 0}, {0, 1, 0}, {1, 0, 1}});
  const float r = std::sqrt(0.5f);
  const int normals = fixture.addVec3({{r, r, 0}, {r, r, 0}, {r, r, 0}});
  const int mesh = fixture.addMesh({{"POSITION", positions}, {"NORMAL", normals}});
  fixture.addNode({{"mesh", mesh}, {"scale", {1, 4, 1}}});
  fixture.writeGlb(dir / "stretched.glb");
  const auto scene = loadGltfFile(dir / "stretched.glb");
  // Inverse transpose of diag(1,4,1) is diag(1,1/4,1): (1, 1/4, 0) normalized.
  const glm::vec3 expected = glm::normalize(glm::vec3(1.0f, 0.25f, 0.0f));
  expectVec3Near(scene.vertices[0].normal, expected);
  // ...which is also the stretched triangle's true geometric normal, up to orientation.
  EXPECT_NEAR(std::abs(glm::dot(windingNormal(scene, 0), expected)), 1.0f, kExact);
}

TEST(GltfLoader, MissingNormalsAreAreaWeightedAverages) {
  TempDir dir;
  GltfFixture fixture;
  // Two triangles share vertex 0: a big one facing +Z (area 2) and a small one facing +X (area 0.5).
  const int positions = fixture.addVec3({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 1, 0}, {0, 0, 1}});
  const int indices = fixture.addScalars<uint32_t>({0, 1, 2, 0, 3, 4}, kUnsignedInt);
  const int mesh = fixture.addMesh({{"POSITION", positions}}, indices);
  fixture.addNode({{"mesh", mesh}});
  fixture.writeGlb(dir / "no_normals.glb");
  const auto scene = loadGltfFile(dir / "no_normals.glb");
  // Face normals scaled by twice the area: (0,0,4) and (1,0,0).
  expectVec3Near(scene.vertices[0].normal, glm::normalize(glm::vec3(1, 0, 4)));
  expectVec3Near(scene.vertices[1].normal, {0, 0, 1});
  expectVec3Near(scene.vertices[4].normal, {1, 0, 0});
}

TEST(GltfLoader, AcceptsEveryIndexTypeAndNone) {
  TempDir dir;
  GltfFixture fixture;
  const int positions = fixture.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const int u8 = fixture.addScalars<uint8_t>({0, 1, 2, 0}, kUnsignedByte);
  fixture.doc["accessors"][u8]["count"] = 3;
  const int u16 = fixture.addScalars<uint16_t>({0, 1, 2, 0}, kUnsignedShort);
  fixture.doc["accessors"][u16]["count"] = 3;
  const int u32 = fixture.addScalars<uint32_t>({0, 1, 2}, kUnsignedInt);
  for (int indices : {u8, u16, u32, -1}) fixture.addNode({{"mesh", fixture.addMesh({{"POSITION", positions}}, indices)}});
  fixture.writeGlb(dir / "index_types.glb");
  const auto scene = loadGltfFile(dir / "index_types.glb");
  ASSERT_EQ(scene.triangleCount(), 4u);
  EXPECT_EQ(scene.surface_count, 4u);
  for (size_t t = 0; t < 4; ++t) {
    for (int corner = 0; corner < 3; ++corner)
      EXPECT_EQ(scene.indices[3 * t + corner], 3 * t + corner);  // each surface's own 3 vertices
    expectVec3Near(windingNormal(scene, t), {0, 0, 1});
  }
}

TEST(GltfLoader, TexcoordsFloatAndNormalizedIntegers) {
  TempDir dir;
  GltfFixture fixture;
  const int positions = fixture.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const int floats = fixture.addVec2({{0.25f, 0.5f}, {1, 0}, {0, 1}});
  const int bytes = fixture.addScalars<uint8_t>({51, 255, 0, 0, 255, 102, 0, 0}, kUnsignedByte, "VEC2", true);
  fixture.doc["accessors"][bytes]["count"] = 3;
  const int shorts = fixture.addScalars<uint16_t>({65535, 0, 13107, 65535, 0, 0}, kUnsignedShort, "VEC2", true);
  for (int uv : {floats, bytes, shorts})
    fixture.addNode({{"mesh", fixture.addMesh({{"POSITION", positions}, {"TEXCOORD_0", uv}})}});
  fixture.writeGlb(dir / "uvs.glb");
  const auto scene = loadGltfFile(dir / "uvs.glb");
  ASSERT_EQ(scene.vertices.size(), 9u);
  EXPECT_EQ(scene.vertices[0].uv, glm::vec2(0.25f, 0.5f));
  EXPECT_NEAR(scene.vertices[3].uv.x, 0.2f, kExact);  // 51 / 255
  EXPECT_NEAR(scene.vertices[3].uv.y, 1.0f, kExact);
  EXPECT_NEAR(scene.vertices[5].uv.y, 0.4f, kExact);  // 102 / 255
  EXPECT_NEAR(scene.vertices[6].uv.x, 1.0f, kExact);
  EXPECT_NEAR(scene.vertices[7].uv.x, 0.2f, kExact);  // 13107 / 65535
}

TEST(GltfLoader, NonTrianglePrimitivesAreSkippedWithAWarningNamingThem) {
  TempDir dir;
  GltfFixture fixture;
  const int mesh = fixture.addStandardTriangle();
  fixture.doc["meshes"][mesh]["name"] = "wire_and_face";
  nlohmann::json lines = fixture.doc["meshes"][mesh]["primitives"][0];
  lines["mode"] = 1;  // LINES
  lines.erase("indices");
  fixture.doc["meshes"][mesh]["primitives"].push_back(lines);
  fixture.writeGlb(dir / "lines.glb");
  const auto scene = loadGltfFile(dir / "lines.glb");
  EXPECT_EQ(scene.triangleCount(), 1u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("wire_and_face"), std::string::npos) << scene.warnings[0];
  EXPECT_NE(scene.warnings[0].find("primitive 1"), std::string::npos) << scene.warnings[0];
}

TEST(GltfLoader, MaterialsAndBaseColourTextureFromFileAndBufferView) {
  TempDir dir;
  // A 2x1 PNG: red, then half-transparent green.
  const uint8_t pixels[8] = {255, 0, 0, 255, 0, 255, 0, 128};
  ASSERT_TRUE(stbi_write_png((dir / "albedo.png").c_str(), 2, 1, 4, pixels, 8));
  const std::vector<uint8_t> png = isd::test::readBytesFile(dir / "albedo.png");

  GltfFixture fixture;
  const int mesh = fixture.addStandardTriangle();
  const int png_view = fixture.addView(png.data(), png.size());
  fixture.doc["images"] = {{{"uri", "albedo.png"}}, {{"bufferView", png_view}, {"mimeType", "image/png"}}};
  fixture.doc["textures"] = {{{"source", 0}}, {{"source", 1}}};
  fixture.doc["materials"] = {
      {{"name", "painted"},
       {"pbrMetallicRoughness",
        {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}, {"metallicFactor", 0.25}, {"roughnessFactor", 0.75},
         {"baseColorTexture", {{"index", 0}}}}}},
      {{"name", "embedded"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}}};
  fixture.doc["meshes"][mesh]["primitives"][0]["material"] = 0;
  fixture.writeGltfWithBin(dir / "textured.gltf");
  const auto scene = loadGltfFile(dir / "textured.gltf");

  ASSERT_EQ(scene.materials.size(), 2u);
  const auto& painted = scene.materials[0];
  EXPECT_EQ(painted.name, "painted");
  EXPECT_EQ(painted.base_color, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  EXPECT_EQ(painted.metallic, 0.25f);
  EXPECT_EQ(painted.roughness, 0.75f);
  ASSERT_EQ(scene.textures.size(), 2u);
  ASSERT_GE(painted.base_color_texture, 0);
  const auto& texture = scene.textures[static_cast<size_t>(painted.base_color_texture)];
  EXPECT_EQ(texture.width, 2);
  EXPECT_EQ(texture.height, 1);
  EXPECT_EQ(texture.rgba8, std::vector<uint8_t>(pixels, pixels + 8));
  const auto& embedded = scene.materials[1];
  EXPECT_EQ(embedded.metallic, 1.0f);  // glTF defaults when factors are absent
  EXPECT_EQ(embedded.roughness, 1.0f);
  EXPECT_EQ(scene.textures[static_cast<size_t>(embedded.base_color_texture)].rgba8, texture.rgba8);
}

TEST(GltfLoader, PerspectiveCamerasInNodeOrderOrthographicSkipped) {
  TempDir dir;
  GltfFixture fixture;
  fixture.addStandardTriangle();
  fixture.doc["cameras"] = {{{"type", "perspective"}, {"name", "near"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}},
                            {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}},
                            {{"type", "perspective"}, {"name", "turned"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}}}}};
  // Node order 1, 2, 3; the hierarchy visits node 3 (child of 1) before node 2.
  const float s = std::sqrt(0.5f);
  const int turned = 3;
  fixture.addNode({{"camera", 0}, {"translation", {0, 0, 5}}, {"children", {turned}}});
  fixture.addNode({{"camera", 1}});
  // 90 degrees about +Y: looks down -X instead of -Z; relative to its parent at (0,0,5).
  fixture.addNode({{"camera", 2}, {"rotation", {0, s, 0, s}}, {"translation", {1, 0, 0}}}, false);
  fixture.writeGlb(dir / "cameras.glb");
  const auto scene = loadGltfFile(dir / "cameras.glb");

  ASSERT_EQ(scene.cameras.size(), 2u);
  EXPECT_EQ(scene.cameras[0].name, "near");
  expectVec3Near(scene.cameras[0].eye, {0, 0, 5});
  expectVec3Near(scene.cameras[0].target, {0, 0, 4});
  expectVec3Near(scene.cameras[0].up, {0, 1, 0});
  EXPECT_NEAR(scene.cameras[0].yfov_degrees, 0.5f * 180.0f / 3.14159265f, 1e-4f);
  EXPECT_EQ(scene.cameras[1].name, "turned");
  expectVec3Near(scene.cameras[1].eye, {1, 0, 5});
  expectVec3Near(glm::normalize(scene.cameras[1].target - scene.cameras[1].eye), {-1, 0, 0});
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("orthographic"), std::string::npos);
}

TEST(GltfLoader, DefaultSceneIndexChoosesWhatIsDrawnAndInstancesCountSeparately) {
  TempDir dir;
  GltfFixture fixture;
  const int mesh = fixture.addStandardTriangle();
  const int first = fixture.addNode({{"mesh", mesh}, {"translation", {5, 0, 0}}}, false);
  const int second = fixture.addNode({{"mesh", mesh}, {"translation", {9, 0, 0}}}, false);
  fixture.doc["scenes"].push_back({{"nodes", {first, second}}});
  fixture.doc["scene"] = 1;
  fixture.writeGlb(dir / "scenes.glb");
  const auto scene = loadGltfFile(dir / "scenes.glb");
  EXPECT_EQ(scene.triangleCount(), 2u);
  EXPECT_EQ(scene.surface_count, 2u);
  EXPECT_EQ(scene.bbox_min.x, 5.0f);  // scene 0's node at the origin is not drawn
  EXPECT_EQ(scene.bbox_max.x, 10.0f);
}

TEST(GltfLoader, RequiredTextureTransformIsAcceptedWithAWarning) {
  TempDir dir;
  GltfFixture fixture;
  fixture.addStandardTriangle();
  fixture.doc["extensionsUsed"] = {"KHR_texture_transform"};
  fixture.doc["extensionsRequired"] = {"KHR_texture_transform"};
  fixture.writeGlb(dir / "transform.glb");
  const auto scene = loadGltfFile(dir / "transform.glb");
  EXPECT_EQ(scene.triangleCount(), 1u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("KHR_texture_transform"), std::string::npos);
}

}  // namespace
