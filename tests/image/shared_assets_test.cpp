// Every shared scene with every shared envmap renders without error or validation message, and
// gives a finite, non-black image. Skips (with a message) when ../shared/assets is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "image/render_fixture.h"
#include "io/envmap_io.h"
#include "render/camera_setup.h"
#include "render/irradiance.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace isd::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesWithExtensions(const fs::path& folder, std::initializer_list<const char*> extensions) {
  std::vector<fs::path> found;
  if (!fs::exists(folder)) return found;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    for (const char* extension : extensions)
      if (entry.path().extension() == extension) found.push_back(entry.path());
  std::sort(found.begin(), found.end());
  return found;
}

TEST(SharedAssets, EverySceneWithEveryEnvmapRendersCleanly) {
  const fs::path assets = ISD_SHARED_ASSETS_DIR;
  auto scenes = filesWithExtensions(assets / "scenes", {".gltf", ".glb"});
  auto envmaps = filesWithExtensions(assets / "envmaps", {".hdr", ".exr"});
  if (scenes.empty() || envmaps.empty()) GTEST_SKIP() << "shared assets not found under " << assets;

  std::vector<ImageRGB> loaded_envmaps;
  for (const auto& path : envmaps) loaded_envmaps.push_back(io::loadEnvmap(path));
  constexpr int kWidth = 96, kHeight = 72;
  gpu::Context& context = sharedContext();
  for (const auto& scene_path : scenes) {
    scene::Scene scene = scene::loadGltfFile(scene_path);
    scene::Camera camera = scene.cameras.empty() ? scene::frameCamera(scene, 45.0f) : scene.cameras.front();
    float diagonal = glm::length(scene.bbox_max - scene.bbox_min);
    render::CameraFrame frame = render::makeCameraFrame(camera, kWidth, kHeight, 1e-3f * diagonal);
    for (size_t e = 0; e < envmaps.size(); ++e) {
      SCOPED_TRACE(scene_path.filename().string() + " with " + envmaps[e].filename().string());
      render::RenderSettings settings;
      settings.width = kWidth;
      settings.height = kHeight;
      settings.mirror_mode = shared::kMirrorMetallic;
      settings.irradiance_sh = render::diffuseIrradianceSh(loaded_envmaps[e]);
      render::Renderer renderer(context, scene, loaded_envmaps[e], settings);
      ImageRGB image = renderer.render(frame);  // throws on a validation message (ISD_VALIDATION_FATAL)
      double sum = 0.0;
      bool finite = true;
      for (float v : image.texels) {
        finite = finite && std::isfinite(v);
        sum += v;
      }
      EXPECT_TRUE(finite);
      EXPECT_GT(sum, 0.0);
    }
  }
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

}  // namespace
}  // namespace isd::test
