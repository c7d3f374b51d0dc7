// Gaps the bad-input suite left in the path-safety and size rules (docs/robustness.md): images
// obey the same folder rule as buffers (a symlink leading outside included), and a texture's size
// is checked from its header before it is decoded.
#include <filesystem>

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include "io/expect_error.h"
#include "io/temp_dir.h"
#include "scene/gltf_fixture.h"
#include "scene/gltf_loader.h"

namespace isd::scene {
namespace {

using isd::test::GltfFixture;
using isd::test::TempDir;

std::vector<uint8_t> png(int width) {
  const std::vector<uint8_t> rgba(static_cast<size_t>(width) * 4, 200);
  std::vector<uint8_t> png;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
      },
      &png, width, 1, 4, rgba.data(), width * 4);
  return png;
}

GltfFixture texturedTriangle(const nlohmann::json& image) {
  GltfFixture fixture;
  const int mesh = fixture.addStandardTriangle();
  fixture.doc["images"] = {image};
  fixture.doc["textures"] = {{{"source", 0}}};
  fixture.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  fixture.doc["meshes"][mesh]["primitives"][0]["material"] = 0;
  return fixture;
}

TEST(GltfPathSafety, BaseColourImageThroughASymlinkLeavingTheFolderIsRefused) {
  TempDir dir;
  std::filesystem::create_directories(dir / "scene");
  isd::test::writeBytesFile(dir / "outside.png", png(1));
  std::filesystem::create_symlink(dir / "outside.png", dir / "scene" / "albedo.png");
  texturedTriangle({{"uri", "albedo.png"}}).writeGlb(dir / "scene" / "linked.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "scene" / "linked.glb"), ExitCode::kBadScene, "refused");
  // The same image inside the folder loads: the rule, not the image, refused it.
  std::filesystem::remove(dir / "scene" / "albedo.png");
  std::filesystem::copy_file(dir / "outside.png", dir / "scene" / "albedo.png");
  EXPECT_EQ(loadGltfFile(dir / "scene" / "linked.glb").textures.size(), 1u);
}

TEST(GltfPathSafety, TextureClaimingAnAbsurdSizeIsRefusedBeforeDecoding) {
  TempDir dir;
  // A real (well-compressed) PNG one texel wider than the 16384 side limit.
  const std::vector<uint8_t> wide = png(16385);
  GltfFixture fixture = texturedTriangle({{"bufferView", 0}, {"mimeType", "image/png"}});
  fixture.doc["images"][0]["bufferView"] = fixture.addView(wide.data(), wide.size());
  fixture.writeGlb(dir / "huge_texture.glb");
  ISD_EXPECT_ERROR(loadGltfFile(dir / "huge_texture.glb"), ExitCode::kBadScene, "absurd size 16385 x 1");
}

}  // namespace
}  // namespace isd::scene
