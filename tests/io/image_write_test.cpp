// writeExr / writePng: content, atomicity (no partial or temporary files on failure), parent
// folder creation, and errors naming the path.
#include <gtest/gtest.h>
#include <stb_image.h>

#include "core/tonemap.h"
#include "io/atomic_file.h"
#include "io/expect_error.h"
#include "io/image_write.h"
#include "io/temp_dir.h"

namespace {

using isd::ExitCode;
using isd::ImageRGB;
using isd::test::TempDir;

ImageRGB makeGradient(int width, int height) {
  ImageRGB image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      image.at(x, y)[0] = 0.1f * x;
      image.at(x, y)[1] = 0.2f * y;
      image.at(x, y)[2] = 5.0f;
    }
  return image;
}

TEST(ImageWrite, PngHoldsTheTonemappedBytes) {
  TempDir dir;
  const ImageRGB image = makeGradient(16, 9);
  isd::io::writePng(dir / "out.png", image, 1.5f);
  int width = 0, height = 0, channels = 0;
  stbi_uc* decoded = stbi_load((dir / "out.png").c_str(), &width, &height, &channels, 3);
  ASSERT_NE(decoded, nullptr);
  ASSERT_EQ(width, 16);
  ASSERT_EQ(height, 9);
  const std::vector<uint8_t> expected = isd::tonemapToSrgb8(image, 1.5f);
  // PNG is lossless: the decoded bytes are exactly the tonemapper's.
  EXPECT_EQ(std::vector<uint8_t>(decoded, decoded + expected.size()), expected);
  stbi_image_free(decoded);
}

TEST(ImageWrite, CreatesParentFoldersAndLeavesNoTemporaryFiles) {
  TempDir dir;
  const auto folder = dir / "a" / "b";
  isd::io::writeExr(folder / "image.exr", makeGradient(4, 2));
  isd::io::writePng(folder / "image.png", makeGradient(4, 2), 1.0f);
  auto entries = isd::test::folderEntries(folder);
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"image.exr", "image.png"}));
}

TEST(ImageWrite, OverwritesAnExistingFileCompletely) {
  TempDir dir;
  isd::io::writeExr(dir / "image.exr", makeGradient(64, 32));
  const ImageRGB smaller = makeGradient(3, 2);
  isd::io::writeExr(dir / "image.exr", smaller);
  EXPECT_EQ(isd::io::readExr(dir / "image.exr").texels, smaller.texels);
  EXPECT_EQ(isd::test::folderEntries(dir.path()).size(), 1u);
}

TEST(ImageWrite, UnwritableTargetIsAFileAccessErrorAndLeavesNothing) {
  TempDir dir;
  isd::test::writeTextFile(dir / "not_a_folder", "x");
  ISD_EXPECT_ERROR(isd::io::writeExr(dir / "not_a_folder" / "out.exr", makeGradient(4, 2)),
                   ExitCode::kFileAccess, "out.exr");
  ISD_EXPECT_ERROR(isd::io::writePng(dir / "not_a_folder" / "out.png", makeGradient(4, 2), 1.0f),
                   ExitCode::kFileAccess, "out.png");
  std::filesystem::create_directory(dir / "taken.exr");
  ISD_EXPECT_ERROR(isd::io::writeExr(dir / "taken.exr", makeGradient(4, 2)), ExitCode::kFileAccess,
                   "taken.exr");
  auto entries = isd::test::folderEntries(dir.path());
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"not_a_folder", "taken.exr"}));
}

TEST(ImageWrite, ReadOnlyFolderLeavesNoPartialFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: folder permissions do not stop writes";
  TempDir dir;
  std::filesystem::create_directory(dir / "locked");
  std::filesystem::permissions(dir / "locked", std::filesystem::perms::owner_read |
                                                   std::filesystem::perms::owner_exec);
  ISD_EXPECT_ERROR(isd::io::writePng(dir / "locked" / "out.png", makeGradient(4, 2), 1.0f),
                   ExitCode::kFileAccess, "out.png");
  EXPECT_TRUE(isd::test::folderEntries(dir / "locked").empty());
}

// The writers are handed a temporary file; the error must name the file the user asked for.
TEST(ImageWrite, WriterFailureNamesTheTargetNotTheTemporaryFile) {
  // Nobody, root included, can create a regular file at the top of /proc.
  if (!std::filesystem::is_directory("/proc/self")) GTEST_SKIP() << "no procfs here";
  const std::filesystem::path target = "/proc/isd_image_write_test.exr";
  try {
    isd::io::writeExr(target, makeGradient(4, 2));
    ADD_FAILURE() << "writing " << target << " succeeded";
  } catch (const isd::Error& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.code(), ExitCode::kFileAccess) << message;
    EXPECT_NE(message.find("'" + target.string() + "'"), std::string::npos) << message;
    EXPECT_EQ(message.find(".tmp-"), std::string::npos) << message;
  }
}

TEST(CheckWritable, RefusesWhatAWriteWouldRefuseAndLeavesNoFile) {
  TempDir dir;
  isd::test::writeTextFile(dir / "not_a_folder", "x");
  ISD_EXPECT_ERROR(isd::io::checkWritable(dir / "not_a_folder" / "out.exr"), ExitCode::kFileAccess,
                   "'" + (dir / "not_a_folder" / "out.exr").string() + "'");
  std::filesystem::create_directory(dir / "taken.exr");
  ISD_EXPECT_ERROR(isd::io::checkWritable(dir / "taken.exr"), ExitCode::kFileAccess, "it is a directory");
  if (std::filesystem::is_directory("/proc/self"))
    ISD_EXPECT_ERROR(isd::io::checkWritable("/proc/isd_check_writable_test.exr"), ExitCode::kFileAccess,
                     "cannot create a file in its folder");
  // A writable target: its folders are made, and no file is left, not even the probe.
  isd::io::checkWritable(dir / "new" / "out.exr");
  EXPECT_TRUE(std::filesystem::is_directory(dir / "new"));
  EXPECT_TRUE(isd::test::folderEntries(dir / "new").empty());
  auto entries = isd::test::folderEntries(dir.path());
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"new", "not_a_folder", "taken.exr"}));
}

TEST(ImageWrite, EmptyOrInconsistentImageIsABug) {
  TempDir dir;
  ISD_EXPECT_ERROR(isd::io::writeExr(dir / "empty.exr", ImageRGB()), ExitCode::kInternal, "empty.exr");
  ImageRGB inconsistent(4, 4);
  inconsistent.texels.resize(5);
  ISD_EXPECT_ERROR(isd::io::writePng(dir / "bad.png", inconsistent, 1.0f), ExitCode::kInternal, "bad.png");
  EXPECT_TRUE(isd::test::folderEntries(dir.path()).empty());
}

}  // namespace
