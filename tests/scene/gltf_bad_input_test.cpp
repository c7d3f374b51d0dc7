// Every kind of bad scene input is refused with the documented exit code and a message that names
// the file (and, where useful, what is wrong), never a crash, hang or half-loaded scene.
#include <cmath>
#include <limits>
#include <random>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "io/expect_error.h"
#include "io/temp_dir.h"
#include "scene/gltf_fixture.h"
#include "scene/gltf_loader.h"

namespace {

using isd::ExitCode;
using isd::scene::loadGltfFile;
using isd::test::GltfFixture;
using isd::test::TempDir;

// A valid one-triangle document; tests break one thing in it.
GltfFixture validTriangle() {
  GltfFixture fixture;
  fixture.addStandardTriangle();
  return fixture;
}

TEST(GltfBadInput, MissingFileOrDirectory) {
  TempDir dir;
  ISD_EXPECT_ERROR(loadGltfFile(dir / "absent.gltf"), ExitCode::kFileAccess, "absent.gltf");
  std::filesystem::create_directory(dir / "folder.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "folder.glb"), ExitCode::kFileAccess, "folder.glb");
}

TEST(GltfBadInput, SpecialFileIsRefusedWithoutBlocking) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "pipe.glb").c_str(), 0600), 0);
  ISD_EXPECT_ERROR(loadGltfFile(dir / "pipe.glb"), ExitCode::kFileAccess, "pipe.glb");
  // A buffer URI naming a FIFO inside the folder is refused too (tinygltf would block on it).
  ASSERT_EQ(::mkfifo((dir / "pipe.bin").c_str(), 0600), 0);
  const GltfFixture fixture = validTriangle();
  GltfFixture::writeText(dir / "scene.gltf",
                         fixture.withBuffer({{"byteLength", fixture.bin.size()}, {"uri", "pipe.bin"}}).dump());
  ISD_EXPECT_ERROR(loadGltfFile(dir / "scene.gltf"), ExitCode::kFileAccess, "pipe.bin");
}

TEST(GltfBadInput, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: file permissions do not stop reads";
  TempDir dir;
  validTriangle().writeGlb(dir / "locked.glb");
  std::filesystem::permissions(dir / "locked.glb", std::filesystem::perms::none);
  ISD_EXPECT_ERROR(loadGltfFile(dir / "locked.glb"), ExitCode::kFileAccess, "locked.glb");
}

TEST(GltfBadInput, EmptyFile) {
  TempDir dir;
  isd::test::writeTextFile(dir / "empty.gltf", "");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "empty.gltf"), ExitCode::kBadScene, "empty.gltf");
}

TEST(GltfBadInput, TruncatedGlbAtEveryStructuralPoint) {
  TempDir dir;
  const std::vector<uint8_t> glb = validTriangle().glb();
  const uint32_t json_length = glb[12] | glb[13] << 8;
  // Inside the header, inside the JSON chunk, inside the BIN chunk header, inside BIN, 1 short.
  for (const size_t keep : {size_t{5}, size_t{16}, size_t{20 + json_length / 2}, size_t{20 + json_length + 4},
                            size_t{20 + json_length + 8 + 6}, glb.size() - 1}) {
    const auto path = dir / ("cut_" + std::to_string(keep) + ".glb");
    isd::test::writeBytesFile(path, std::vector<uint8_t>(glb.begin(), glb.begin() + static_cast<long>(keep)));
    ISD_EXPECT_ERROR(loadGltfFile(path), ExitCode::kBadScene, path.filename().string());
    ISD_EXPECT_ERROR(loadGltfFile(path), ExitCode::kBadScene, "truncated");
  }
}

TEST(GltfBadInput, GlbWithWrongVersionOrChunkTypes) {
  TempDir dir;
  std::vector<uint8_t> glb = validTriangle().glb();
  std::vector<uint8_t> version_one = glb;
  version_one[4] = 1;
  isd::test::writeBytesFile(dir / "v1.glb", version_one);
  ISD_EXPECT_ERROR(loadGltfFile(dir / "v1.glb"), ExitCode::kBadScene, "version 1");
  std::vector<uint8_t> not_json = glb;
  not_json[16] = 'X';
  isd::test::writeBytesFile(dir / "chunk.glb", not_json);
  ISD_EXPECT_ERROR(loadGltfFile(dir / "chunk.glb"), ExitCode::kBadScene, "chunk.glb");
}

TEST(GltfBadInput, InvalidJson) {
  TempDir dir;
  isd::test::writeTextFile(dir / "broken.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ ");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "broken.gltf"), ExitCode::kBadScene, "broken.gltf");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "broken.gltf"), ExitCode::kBadScene, "invalid JSON");
  isd::test::writeTextFile(dir / "deep.gltf", std::string(100000, '[') + std::string(100000, ']'));
  ISD_EXPECT_ERROR(loadGltfFile(dir / "deep.gltf"), ExitCode::kBadScene, "deep.gltf");
}

TEST(GltfBadInput, JsonThatIsNotGltf2) {
  TempDir dir;
  isd::test::writeTextFile(dir / "array.gltf", "[1, 2, 3]");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "array.gltf"), ExitCode::kBadScene, "array.gltf");
  isd::test::writeTextFile(dir / "noasset.gltf", "{\"meshes\": []}");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "noasset.gltf"), ExitCode::kBadScene, "asset.version");
  isd::test::writeTextFile(dir / "v1.gltf", "{\"asset\": {\"version\": \"1.0\"}}");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "v1.gltf"), ExitCode::kBadScene, "1.0");
  GltfFixture wrong_types = validTriangle();
  wrong_types.doc["nodes"][0]["mesh"] = "zero";
  wrong_types.doc["accessors"][0]["count"] = -3;
  wrong_types.writeGlb(dir / "types.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "types.glb"), ExitCode::kBadScene, "types.glb");
}

TEST(GltfBadInput, AccessorOutOfRange) {
  TempDir dir;
  GltfFixture too_many = validTriangle();
  too_many.doc["accessors"][0]["count"] = 4;  // 4 VEC3 floats = 48 bytes, the view has 36
  too_many.writeGlb(dir / "count.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "count.glb"), ExitCode::kBadScene, "out of range");
  GltfFixture shifted = validTriangle();
  shifted.doc["accessors"][0]["byteOffset"] = 4;
  shifted.writeGlb(dir / "offset.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "offset.glb"), ExitCode::kBadScene, "offset.glb");
  GltfFixture huge = validTriangle();
  huge.doc["accessors"][0]["count"] = uint64_t{1} << 62;  // must not overflow or allocate
  huge.writeGlb(dir / "huge.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "huge.glb"), ExitCode::kBadScene, "huge.glb");
  GltfFixture missing = validTriangle();
  missing.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99;
  missing.writeGlb(dir / "missing.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "missing.glb"), ExitCode::kBadScene, "accessor 99");
  GltfFixture wrong_type = validTriangle();
  wrong_type.doc["accessors"][0]["type"] = "VEC2";
  wrong_type.writeGlb(dir / "type.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "type.glb"), ExitCode::kBadScene, "POSITION");
  GltfFixture sparse = validTriangle();
  sparse.doc["accessors"][0]["sparse"] = {{"count", 1}, {"indices", {{"bufferView", 0}, {"componentType", 5125}}},
                                          {"values", {{"bufferView", 1}}}};
  sparse.writeGlb(dir / "sparse.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "sparse.glb"), ExitCode::kBadScene, "sparse");
}

TEST(GltfBadInput, BufferViewOutOfRange) {
  TempDir dir;
  GltfFixture beyond = validTriangle();
  beyond.doc["bufferViews"][1]["byteLength"] = 4000;
  beyond.writeGltfWithBin(dir / "view.gltf");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "view.gltf"), ExitCode::kBadScene, "bufferView 1");
  GltfFixture bad_buffer = validTriangle();
  bad_buffer.doc["bufferViews"][0]["buffer"] = 3;
  bad_buffer.writeGlb(dir / "buffer.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "buffer.glb"), ExitCode::kBadScene, "buffer.glb");
  GltfFixture image_view = validTriangle();
  image_view.doc["images"] = {{{"bufferView", 42}, {"mimeType", "image/png"}}};
  image_view.writeGlb(dir / "image_view.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "image_view.glb"), ExitCode::kBadScene, "image 0");
}

TEST(GltfBadInput, IndexPastTheVertexCount) {
  TempDir dir;
  GltfFixture fixture;
  const int positions = fixture.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const int indices = fixture.addScalars<uint32_t>({0, 1, 3}, isd::test::kUnsignedInt);
  fixture.addNode({{"mesh", fixture.addMesh({{"POSITION", positions}}, indices, -1, "body")}});
  fixture.writeGlb(dir / "index.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "index.glb"), ExitCode::kBadScene, "index.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "index.glb"), ExitCode::kBadScene, "index 3");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "index.glb"), ExitCode::kBadScene, "'body'");
}

TEST(GltfBadInput, ExternalBufferMissingOrTruncated) {
  TempDir dir;
  const GltfFixture fixture = validTriangle();
  fixture.writeGltfWithBin(dir / "scene.gltf", "geometry.bin");
  std::filesystem::remove(dir / "geometry.bin");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "scene.gltf"), ExitCode::kFileAccess, "geometry.bin");
  std::vector<uint8_t> short_bin(fixture.bin.begin(), fixture.bin.end() - 8);
  isd::test::writeBytesFile(dir / "geometry.bin", short_bin);
  ISD_EXPECT_ERROR(loadGltfFile(dir / "scene.gltf"), ExitCode::kBadScene, "truncated");
}

TEST(GltfBadInput, UrisEscapingTheSceneFolderAreRefused) {
  TempDir dir;
  const GltfFixture fixture = validTriangle();
  std::filesystem::create_directories(dir / "scene" / "sub");
  GltfFixture::writeFile(dir / "outside.bin", fixture.bin);  // exists, so only the rule refuses it
  std::filesystem::create_symlink(dir / "outside.bin", dir / "scene" / "link.bin");
  const std::string outside = (dir / "outside.bin").string();
  for (const std::string& uri : {std::string("../outside.bin"), std::string("sub/../../outside.bin"),
                                 std::string("%2e%2e/outside.bin"), outside, "file://" + outside,
                                 std::string("http://example.com/outside.bin"), std::string("link.bin")}) {
    const auto path = dir / "scene" / "escape.gltf";
    GltfFixture::writeText(path, fixture.withBuffer({{"byteLength", fixture.bin.size()}, {"uri", uri}}).dump());
    ISD_EXPECT_ERROR(loadGltfFile(path), ExitCode::kBadScene, "escape.gltf");
    ISD_EXPECT_ERROR(loadGltfFile(path), ExitCode::kBadScene, "refused");
  }
  // Images follow the same rule, even ones the renderer would not decode.
  GltfFixture image = validTriangle();
  image.doc["images"] = {{{"uri", "../outside.png"}}};
  image.writeGlb(dir / "scene" / "image.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "scene" / "image.glb"), ExitCode::kBadScene, "refused");
}

TEST(GltfBadInput, DataUriOfTheWrongSizeOrEncoding) {
  TempDir dir;
  const GltfFixture fixture = validTriangle();
  GltfFixture::writeText(dir / "short.gltf",
                         fixture.withBuffer({{"byteLength", fixture.bin.size() + 100}, {"uri", fixture.dataUri()}}).dump());
  ISD_EXPECT_ERROR(loadGltfFile(dir / "short.gltf"), ExitCode::kBadScene, "short.gltf");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "short.gltf"), ExitCode::kBadScene, "data: URI");
  GltfFixture::writeText(dir / "plain.gltf",
                         fixture.withBuffer({{"byteLength", 3}, {"uri", "data:application/octet-stream,abc"}}).dump());
  ISD_EXPECT_ERROR(loadGltfFile(dir / "plain.gltf"), ExitCode::kBadScene, "base64");
}

TEST(GltfBadInput, NonFinitePositionsAndTransforms) {
  TempDir dir;
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    GltfFixture fixture;
    const int positions = fixture.addVec3({{0, 0, 0}, {1, bad, 0}, {0, 1, 0}});
    fixture.addNode({{"mesh", fixture.addMesh({{"POSITION", positions}})}});
    fixture.writeGlb(dir / "position.glb");
    ISD_EXPECT_ERROR(loadGltfFile(dir / "position.glb"), ExitCode::kBadScene, "position.glb");
    ISD_EXPECT_ERROR(loadGltfFile(dir / "position.glb"), ExitCode::kBadScene, "NaN/Inf POSITION at vertex 1");
  }
  // JSON cannot hold NaN, but a huge scale overflows to Inf in float.
  GltfFixture overflow = validTriangle();
  overflow.doc["nodes"][0]["scale"] = {1e30, 1e30, 1e30};
  overflow.doc["nodes"][0]["translation"] = {0, 0, 0};
  GltfFixture child = overflow;
  child.doc["nodes"][0].erase("mesh");
  child.doc["nodes"].push_back({{"mesh", 0}, {"scale", {1e30, 1e30, 1e30}}});
  child.doc["nodes"][0]["children"] = {1};
  child.writeGlb(dir / "transform.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "transform.glb"), ExitCode::kBadScene, "non-finite");
  GltfFixture matrix = validTriangle();
  matrix.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1e39, 0, 0, 1};
  matrix.writeGlb(dir / "matrix.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "matrix.glb"), ExitCode::kBadScene, "matrix.glb");
}

TEST(GltfBadInput, UnsupportedRequiredExtension) {
  TempDir dir;
  GltfFixture fixture = validTriangle();
  fixture.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  fixture.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  fixture.writeGlb(dir / "draco.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "draco.glb"), ExitCode::kBadScene, "KHR_draco_mesh_compression");
}

TEST(GltfBadInput, BaseColourImageThatDoesNotDecode) {
  TempDir dir;
  GltfFixture fixture = validTriangle();
  isd::test::writeTextFile(dir / "albedo.png", "not a png at all");
  fixture.doc["images"] = {{{"uri", "albedo.png"}, {"name", "albedo"}}};
  fixture.doc["textures"] = {{{"source", 0}}};
  fixture.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  fixture.doc["meshes"][0]["primitives"][0]["material"] = 0;
  fixture.writeGltfWithBin(dir / "textured.gltf");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "textured.gltf"), ExitCode::kBadScene, "textured.gltf");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "textured.gltf"), ExitCode::kBadScene, "albedo.png");
  std::filesystem::remove(dir / "albedo.png");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "textured.gltf"), ExitCode::kFileAccess, "albedo.png");
}

TEST(GltfBadInput, BrokenReferencesAndHierarchy) {
  TempDir dir;
  GltfFixture cycle = validTriangle();
  cycle.doc["nodes"].push_back({{"children", {0}}});
  cycle.doc["nodes"][0]["children"] = {1};
  cycle.writeGlb(dir / "cycle.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "cycle.glb"), ExitCode::kBadScene, "reached twice");
  GltfFixture material = validTriangle();
  material.doc["meshes"][0]["primitives"][0]["material"] = 7;
  material.writeGlb(dir / "material.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "material.glb"), ExitCode::kBadScene, "material 7");
  GltfFixture mesh = validTriangle();
  mesh.doc["nodes"][0]["mesh"] = 5;
  mesh.writeGlb(dir / "mesh.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "mesh.glb"), ExitCode::kBadScene, "mesh 5");
  GltfFixture lines_only = validTriangle();
  lines_only.doc["meshes"][0]["primitives"][0]["mode"] = 3;
  lines_only.writeGlb(dir / "lines.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "lines.glb"), ExitCode::kBadScene, "no triangles");
}

// Random damage to a valid GLB (bytes overwritten, or the file cut short) must only ever produce
// a loaded scene or an isd::Error; anything else (another exception, a crash) fails the test.
TEST(GltfBadInput, RandomlyDamagedGlbNeverCrashes) {
  GltfFixture fixture = validTriangle();
  fixture.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 0.5, 0.5, 1}}}}}};
  fixture.doc["meshes"][0]["primitives"][0]["material"] = 0;
  const std::vector<uint8_t> glb = fixture.glb();
  std::mt19937 random(12345);  // fixed seed: the same damage every run
  int refused = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<uint8_t> damaged = glb;
    if (trial % 4 == 0) {
      damaged.resize(random() % glb.size());
    } else {
      for (int hits = 1 + trial % 3; hits > 0; --hits) damaged[random() % damaged.size()] = static_cast<uint8_t>(random());
    }
    try {
      isd::scene::loadGltfFromMemory(damaged, "", "damaged.glb");
    } catch (const isd::Error& error) {
      ++refused;
      EXPECT_NE(std::string(error.what()).find("damaged.glb"), std::string::npos) << error.what();
    }
  }
  EXPECT_GT(refused, 100);  // most damage must be noticed
}

}  // namespace
