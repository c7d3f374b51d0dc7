// `isd make-assets`: writes the default scene and envmap files, which read back unchanged, and
// refuses a command line without --out-dir.
#include <gtest/gtest.h>

#include "app/commands.h"
#include "content/default_envmap.h"
#include "content/default_scene.h"
#include "io/expect_error.h"
#include "io/image_write.h"
#include "io/temp_dir.h"

namespace {

TEST(MakeAssets, WritesTheDefaultSceneAndEnvmap) {
  isd::test::TempDir dir;
  const auto out = dir / "assets" / "nested";
  EXPECT_EQ(isd::app::runMakeAssets({"--out-dir", out.string()}), 0);
  EXPECT_EQ(isd::test::readBytesFile(out / "default_scene.glb"), isd::content::makeDefaultSceneGlb());
  // Float EXR with ZIP is lossless: the file holds exactly the generated map.
  EXPECT_EQ(isd::io::readExr(out / "default_env.exr").texels, isd::content::makeDefaultEnvmap().texels);
  auto entries = isd::test::folderEntries(out);
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"default_env.exr", "default_scene.glb"}));
}

TEST(MakeAssets, RefusesABadCommandLine) {
  ISD_EXPECT_ERROR(isd::app::runMakeAssets({}), isd::ExitCode::kUsage, "--out-dir");
  ISD_EXPECT_ERROR(isd::app::runMakeAssets({"--out", "x"}), isd::ExitCode::kUsage, "--out");
  ISD_EXPECT_ERROR(isd::app::runMakeAssets({"--out-dir", "x", "extra"}), isd::ExitCode::kUsage, "extra");
}

TEST(MakeAssets, UnwritableOutputIsAFileAccessError) {
  isd::test::TempDir dir;
  isd::test::writeTextFile(dir / "file", "x");
  ISD_EXPECT_ERROR(isd::app::runMakeAssets({"--out-dir", (dir / "file").string()}), isd::ExitCode::kFileAccess,
                   "default_scene.glb");
}

}  // namespace
