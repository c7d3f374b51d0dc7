// `isd make-assets --out-dir DIR`: writes the built-in default scene and envmap as ordinary files
// (DIR/default_scene.glb, DIR/default_env.exr), so they can be inspected in other tools or passed
// back to `isd render --scene/--env`.
#include <cstdio>
#include <vector>

#include "app/args.h"
#include "app/commands.h"
#include "content/default_envmap.h"
#include "content/default_scene.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/image_write.h"

namespace isd::app {
namespace {

constexpr const char* kMakeAssetsHelp =
    "usage: isd make-assets --out-dir DIR\n"
    "  writes DIR/default_scene.glb (the built-in mirror scene) and DIR/default_env.exr\n"
    "  (the built-in 1024x512 HDR envmap); DIR is created if needed\n";

void writeBinaryFile(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  io::writeFileAtomically(path, [&](const std::filesystem::path& temp_path) {
    std::FILE* file = std::fopen(temp_path.c_str(), "wb");
    if (!file) throw Error(ExitCode::kFileAccess, "cannot create '" + path.string() + "'");
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    if (std::fclose(file) != 0 || !written)
      throw Error(ExitCode::kFileAccess, "cannot write all of '" + path.string() + "'");
  });
}

}  // namespace

int runMakeAssets(const Words& words) {
  const Args args(words, {"out-dir"}, {"help"});
  if (args.has("help")) {
    std::fputs(kMakeAssetsHelp, stdout);
    return 0;
  }
  if (!args.positional().empty())
    throw Error(ExitCode::kUsage, "make-assets: unexpected argument '" + args.positional()[0] + "'");
  const auto out_dir = args.get("out-dir");
  if (!out_dir || out_dir->empty())
    throw Error(ExitCode::kUsage, std::string("make-assets needs --out-dir DIR\n") + kMakeAssetsHelp);

  const std::filesystem::path scene_path = std::filesystem::path(*out_dir) / "default_scene.glb";
  const std::filesystem::path env_path = std::filesystem::path(*out_dir) / "default_env.exr";
  writeBinaryFile(scene_path, content::makeDefaultSceneGlb());
  io::writeExr(env_path, content::makeDefaultEnvmap());
  std::printf("wrote %s\nwrote %s\n", scene_path.c_str(), env_path.c_str());
  return 0;
}

}  // namespace isd::app
