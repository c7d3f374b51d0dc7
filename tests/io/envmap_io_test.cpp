// loadEnvmap / readExr on small files written by the tests themselves: round trips, clamping,
// format detection by content, and every kind of bad input the loader must refuse.
#include <cmath>
#include <cstring>
#include <limits>

#include <sys/stat.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <Imath/half.h>
#include <gtest/gtest.h>
#include <stb_image_write.h>

#include "io/envmap_io.h"
#include "io/expect_error.h"
#include "io/image_write.h"
#include "io/temp_dir.h"

namespace {

using isd::ExitCode;
using isd::ImageRGB;
using isd::io::loadEnvmap;
using isd::test::TempDir;

// A deterministic HDR test image spanning several orders of magnitude.
ImageRGB makeRamp(int width, int height) {
  ImageRGB image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c)
        image.at(x, y)[c] = std::pow(2.0f, 0.37f * x - 0.61f * y + c) * (1.0f + 0.01f * c);
  return image;
}

// Writes a single-part EXR with the given channels (all of pixel type `type`, OpenEXR wants the
// frame buffer in the file's type when writing), each channel filled with `value`.
void writeCustomExr(const std::filesystem::path& path, int width, int height,
                    const std::vector<std::string>& channel_names, Imf::PixelType type,
                    Imf::Compression compression, float value) {
  Imf::Header header(width, height);
  header.compression() = compression;
  for (const auto& name : channel_names) header.channels().insert(name, Imf::Channel(type));
  const size_t count = static_cast<size_t>(width) * height;
  std::vector<float> floats(count, value);
  std::vector<half> halves(count, half(value));
  std::vector<unsigned> uints(count, static_cast<unsigned>(value));
  char* base = type == Imf::HALF   ? reinterpret_cast<char*>(halves.data())
               : type == Imf::UINT ? reinterpret_cast<char*>(uints.data())
                                   : reinterpret_cast<char*>(floats.data());
  const size_t stride = type == Imf::HALF ? sizeof(half) : 4;
  Imf::FrameBuffer frame;
  // Every channel reads the same plane: they all hold `value`.
  for (const auto& name : channel_names)
    frame.insert(name, Imf::Slice(type, base, stride, stride * width));
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(height);
}

std::string radianceHeader(const std::string& resolution_line) {
  return "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" + resolution_line + "\n";
}

TEST(EnvmapIo, ExrRoundTripIsBitExact) {
  TempDir dir;
  const ImageRGB original = makeRamp(37, 19);
  isd::io::writeExr(dir / "ramp.exr", original);
  // Float channels with lossless ZIP compression must come back bit for bit.
  const ImageRGB read_back = isd::io::readExr(dir / "ramp.exr");
  ASSERT_EQ(read_back.width, 37);
  ASSERT_EQ(read_back.height, 19);
  EXPECT_EQ(read_back.texels, original.texels);
  isd::io::EnvLoadReport report;
  EXPECT_EQ(loadEnvmap(dir / "ramp.exr", &report).texels, original.texels);
  EXPECT_EQ(report.clamped_texels, 0u);
}

TEST(EnvmapIo, NegativeAndNonFiniteComponentsAreClampedAndCounted) {
  TempDir dir;
  ImageRGB image = makeRamp(8, 4);
  image.at(1, 0)[0] = -0.5f;
  image.at(2, 1)[1] = std::numeric_limits<float>::quiet_NaN();
  image.at(2, 1)[2] = -1e-7f;  // same texel twice: still one clamped texel
  image.at(5, 2)[2] = std::numeric_limits<float>::infinity();
  image.at(7, 3)[0] = -std::numeric_limits<float>::infinity();
  isd::io::writeExr(dir / "bad_values.exr", image);

  // readExr returns what is stored; loadEnvmap applies the conventions' clamp.
  EXPECT_TRUE(std::isnan(isd::io::readExr(dir / "bad_values.exr").at(2, 1)[1]));
  isd::io::EnvLoadReport report;
  const ImageRGB loaded = loadEnvmap(dir / "bad_values.exr", &report);
  EXPECT_EQ(report.clamped_texels, 4u);
  EXPECT_EQ(loaded.at(1, 0)[0], 0.0f);
  EXPECT_EQ(loaded.at(2, 1)[1], 0.0f);
  EXPECT_EQ(loaded.at(2, 1)[2], 0.0f);
  EXPECT_EQ(loaded.at(5, 2)[2], 0.0f);
  EXPECT_EQ(loaded.at(7, 3)[0], 0.0f);
  EXPECT_EQ(loaded.at(1, 0)[1], image.at(1, 0)[1]);  // untouched neighbours stay exact
  EXPECT_EQ(loaded.at(0, 0)[0], image.at(0, 0)[0]);
}

TEST(EnvmapIo, RadianceRoundTripWithinRgbePrecision) {
  TempDir dir;
  // Width >= 8 makes stb_image_write use run-length scanlines; width 4 gives flat scanlines.
  for (const int width : {64, 4}) {
    const ImageRGB original = makeRamp(width, width / 2);
    const auto path = dir / ("ramp" + std::to_string(width) + ".hdr");
    ASSERT_TRUE(stbi_write_hdr(path.c_str(), original.width, original.height, 3,
                               original.texels.data()));
    const ImageRGB loaded = loadEnvmap(path);
    ASSERT_EQ(loaded.width, original.width);
    ASSERT_EQ(loaded.height, original.height);
    for (int y = 0; y < loaded.height; ++y) {
      for (int x = 0; x < loaded.width; ++x) {
        const float* want = original.at(x, y);
        const float largest = std::max({want[0], want[1], want[2]});
        for (int c = 0; c < 3; ++c) {
          // RGBE keeps 8 mantissa bits relative to the texel's largest component; the writer
          // truncates and the reader takes the bin centre, so the error is below one step.
          EXPECT_NEAR(loaded.at(x, y)[c], want[c], largest / 128.0f) << x << "," << y << "," << c;
        }
      }
    }
  }
}

TEST(EnvmapIo, RadianceHeaderWithDoubledMagicLineLoads) {
  TempDir dir;
  // Like st_fagans_interior_1k.hdr: "#?RADIANCE" twice, then a comment and an exposure line.
  std::string text = "#?RADIANCE\n#?RADIANCE\n# made by a test\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1\n\n-Y 1 +X 2\n";
  // Flat RGBE: (128,64,0,129) = (128.5, 64.5, 0.5) * 2^(129-136); (0,0,0,0) is black.
  const uint8_t pixels[8] = {128, 64, 0, 129, 0, 0, 0, 0};
  text.append(reinterpret_cast<const char*>(pixels), 8);
  isd::test::writeTextFile(dir / "doubled.hdr", text);
  const ImageRGB loaded = loadEnvmap(dir / "doubled.hdr");
  ASSERT_EQ(loaded.width, 2);
  EXPECT_FLOAT_EQ(loaded.at(0, 0)[0], 128.5f / 128.0f);
  EXPECT_FLOAT_EQ(loaded.at(0, 0)[1], 64.5f / 128.0f);
  EXPECT_FLOAT_EQ(loaded.at(0, 0)[2], 0.5f / 128.0f);
  EXPECT_EQ(loaded.at(1, 0)[0], 0.0f);
}

TEST(EnvmapIo, FormatIsDetectedByContentNotExtension) {
  TempDir dir;
  isd::io::writeExr(dir / "actually_exr.hdr", makeRamp(8, 4));
  EXPECT_EQ(loadEnvmap(dir / "actually_exr.hdr").width, 8);
  const ImageRGB ramp = makeRamp(8, 4);
  ASSERT_TRUE(stbi_write_hdr((dir / "actually_hdr.exr").c_str(), 8, 4, 3, ramp.texels.data()));
  EXPECT_EQ(loadEnvmap(dir / "actually_hdr.exr").width, 8);
}

TEST(EnvmapIo, LuminanceOnlyExrBecomesGrey) {
  TempDir dir;
  writeCustomExr(dir / "grey.exr", 8, 4, {"Y"}, Imf::HALF, Imf::PIZ_COMPRESSION, 0.75f);
  const ImageRGB loaded = loadEnvmap(dir / "grey.exr");
  for (int c = 0; c < 3; ++c) EXPECT_EQ(loaded.at(3, 2)[c], 0.75f);  // 0.75 is exact in half
}

TEST(EnvmapIo, HalfAndUintChannelsConvertToFloat) {
  TempDir dir;
  writeCustomExr(dir / "half.exr", 8, 4, {"R", "G", "B"}, Imf::HALF, Imf::RLE_COMPRESSION, 2.5f);
  EXPECT_EQ(loadEnvmap(dir / "half.exr").at(7, 3)[1], 2.5f);
  writeCustomExr(dir / "uint.exr", 8, 4, {"R", "G", "B"}, Imf::UINT, Imf::ZIPS_COMPRESSION, 7.0f);
  EXPECT_EQ(loadEnvmap(dir / "uint.exr").at(0, 0)[2], 7.0f);
}

TEST(EnvmapIo, MissingChannelsReadAsZero) {
  TempDir dir;
  writeCustomExr(dir / "red_only.exr", 8, 4, {"R"}, Imf::FLOAT, Imf::NO_COMPRESSION, 3.0f);
  const ImageRGB loaded = loadEnvmap(dir / "red_only.exr");
  EXPECT_EQ(loaded.at(1, 1)[0], 3.0f);
  EXPECT_EQ(loaded.at(1, 1)[1], 0.0f);
  EXPECT_EQ(loaded.at(1, 1)[2], 0.0f);
}

TEST(EnvmapIo, NonTwoToOneAspectWarnsButLoads) {
  TempDir dir;
  isd::io::writeExr(dir / "square.exr", makeRamp(8, 8));
  isd::io::EnvLoadReport report;
  EXPECT_EQ(loadEnvmap(dir / "square.exr", &report).width, 8);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("square.exr"), std::string::npos);
  EXPECT_NE(report.warnings[0].find("2:1"), std::string::npos);
}

// ---- bad input: each must be refused with the right exit code and a message naming the file.

TEST(EnvmapIoBadInput, MissingFile) {
  TempDir dir;
  ISD_EXPECT_ERROR(loadEnvmap(dir / "nope.exr"), ExitCode::kFileAccess, "nope.exr");
}

TEST(EnvmapIoBadInput, DirectoryInsteadOfFile) {
  TempDir dir;
  std::filesystem::create_directory(dir / "folder.hdr");
  ISD_EXPECT_ERROR(loadEnvmap(dir / "folder.hdr"), ExitCode::kFileAccess, "folder.hdr");
}

TEST(EnvmapIoBadInput, SpecialFileIsRefusedWithoutBlocking) {
  TempDir dir;
  // Opening a FIFO for reading would block until a writer appears: it must be refused first.
  ASSERT_EQ(::mkfifo((dir / "pipe.hdr").c_str(), 0600), 0);
  ISD_EXPECT_ERROR(loadEnvmap(dir / "pipe.hdr"), ExitCode::kFileAccess, "pipe.hdr");
}

TEST(EnvmapIoBadInput, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: file permissions do not stop reads";
  TempDir dir;
  isd::io::writeExr(dir / "locked.exr", makeRamp(4, 2));
  std::filesystem::permissions(dir / "locked.exr", std::filesystem::perms::none);
  ISD_EXPECT_ERROR(loadEnvmap(dir / "locked.exr"), ExitCode::kFileAccess, "locked.exr");
}

TEST(EnvmapIoBadInput, NotAnImage) {
  TempDir dir;
  isd::test::writeTextFile(dir / "notes.exr", "this is a text file, not an image\n");
  ISD_EXPECT_ERROR(loadEnvmap(dir / "notes.exr"), ExitCode::kBadEnvmap, "notes.exr");
  isd::test::writeTextFile(dir / "empty.hdr", "");
  ISD_EXPECT_ERROR(loadEnvmap(dir / "empty.hdr"), ExitCode::kBadEnvmap, "empty.hdr");
}

TEST(EnvmapIoBadInput, TruncatedExr) {
  TempDir dir;
  isd::io::writeExr(dir / "full.exr", makeRamp(64, 32));
  std::vector<uint8_t> bytes = isd::test::readBytesFile(dir / "full.exr");
  for (const size_t keep : {size_t{6}, size_t{200}, bytes.size() / 2, bytes.size() - 1}) {
    const auto path = dir / ("cut" + std::to_string(keep) + ".exr");
    isd::test::writeBytesFile(path, std::vector<uint8_t>(bytes.begin(), bytes.begin() + keep));
    ISD_EXPECT_ERROR(loadEnvmap(path), ExitCode::kBadEnvmap, path.filename().string());
  }
}

TEST(EnvmapIoBadInput, ExrWithAbsurdDataWindowIsRefusedBeforeAllocating) {
  TempDir dir;
  isd::io::writeExr(dir / "small.exr", makeRamp(4, 2));
  std::vector<uint8_t> bytes = isd::test::readBytesFile(dir / "small.exr");
  // The dataWindow attribute is "dataWindow\0box2i\0" + int32 size (16) + xMin yMin xMax yMax.
  const std::string key("dataWindow\0box2i\0", 17);
  auto found = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
  ASSERT_NE(found, bytes.end());
  const size_t x_max_offset = static_cast<size_t>(found - bytes.begin()) + key.size() + 4 + 8;
  const int32_t huge = 2000000000;
  std::memcpy(&bytes[x_max_offset], &huge, 4);
  isd::test::writeBytesFile(dir / "huge.exr", bytes);
  ISD_EXPECT_ERROR(loadEnvmap(dir / "huge.exr"), ExitCode::kBadEnvmap, "huge.exr");
}

TEST(EnvmapIoBadInput, ExrWithoutColourChannels) {
  TempDir dir;
  writeCustomExr(dir / "depth.exr", 8, 4, {"Z"}, Imf::FLOAT, Imf::ZIP_COMPRESSION, 1.0f);
  ISD_EXPECT_ERROR(loadEnvmap(dir / "depth.exr"), ExitCode::kBadEnvmap, "no R, G, B or Y");
}

TEST(EnvmapIoBadInput, RadianceZeroSize) {
  TempDir dir;
  isd::test::writeTextFile(dir / "zero.hdr", radianceHeader("-Y 0 +X 0"));
  ISD_EXPECT_ERROR(loadEnvmap(dir / "zero.hdr"), ExitCode::kBadEnvmap, "zero.hdr");
  isd::test::writeTextFile(dir / "negative.hdr", radianceHeader("-Y -4 +X 8"));
  ISD_EXPECT_ERROR(loadEnvmap(dir / "negative.hdr"), ExitCode::kBadEnvmap, "negative.hdr");
}

TEST(EnvmapIoBadInput, RadianceAbsurdSizeIsRefusedBeforeAllocating) {
  TempDir dir;
  // 200000 x 100000 texels would be 240 GB as float RGB: must fail from the header alone.
  isd::test::writeTextFile(dir / "huge.hdr", radianceHeader("-Y 100000 +X 200000"));
  ISD_EXPECT_ERROR(loadEnvmap(dir / "huge.hdr"), ExitCode::kBadEnvmap, "absurd size");
  isd::test::writeTextFile(dir / "overflow.hdr", radianceHeader("-Y 99999999999999999999 +X 2"));
  ISD_EXPECT_ERROR(loadEnvmap(dir / "overflow.hdr"), ExitCode::kBadEnvmap, "overflow.hdr");
}

TEST(EnvmapIoBadInput, RadianceUnsupportedLayoutOrFormat) {
  TempDir dir;
  isd::test::writeTextFile(dir / "flipped.hdr", radianceHeader("+Y 2 +X 4"));
  ISD_EXPECT_ERROR(loadEnvmap(dir / "flipped.hdr"), ExitCode::kBadEnvmap, "flipped.hdr");
  isd::test::writeTextFile(dir / "xyze.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n    ");
  ISD_EXPECT_ERROR(loadEnvmap(dir / "xyze.hdr"), ExitCode::kBadEnvmap, "xyze");
  isd::test::writeTextFile(dir / "endless.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n");
  ISD_EXPECT_ERROR(loadEnvmap(dir / "endless.hdr"), ExitCode::kBadEnvmap, "endless.hdr");
}

TEST(EnvmapIoBadInput, RadianceTruncatedOrCorruptPixels) {
  TempDir dir;
  const ImageRGB ramp = makeRamp(32, 16);
  ASSERT_TRUE(stbi_write_hdr((dir / "good.hdr").c_str(), 32, 16, 3, ramp.texels.data()));
  std::vector<uint8_t> bytes = isd::test::readBytesFile(dir / "good.hdr");
  isd::test::writeBytesFile(dir / "cut.hdr",
                            std::vector<uint8_t>(bytes.begin(), bytes.end() - 10));
  ISD_EXPECT_ERROR(loadEnvmap(dir / "cut.hdr"), ExitCode::kBadEnvmap, "truncated");

  // A run-length scanline whose first count byte is 0 (never valid).
  std::string text = radianceHeader("-Y 1 +X 8");
  const uint8_t scanline[6] = {2, 2, 0, 8, 0, 0};
  text.append(reinterpret_cast<const char*>(scanline), 6);
  isd::test::writeTextFile(dir / "corrupt.hdr", text);
  ISD_EXPECT_ERROR(loadEnvmap(dir / "corrupt.hdr"), ExitCode::kBadEnvmap, "corrupt.hdr");

  // A scanline marker announcing a width other than the header's.
  std::string wrong_width = radianceHeader("-Y 1 +X 8");
  const uint8_t marker[4] = {2, 2, 0, 9};
  wrong_width.append(reinterpret_cast<const char*>(marker), 4);
  wrong_width.append(std::string(64, '\x01'));
  isd::test::writeTextFile(dir / "wrong_width.hdr", wrong_width);
  ISD_EXPECT_ERROR(loadEnvmap(dir / "wrong_width.hdr"), ExitCode::kBadEnvmap, "corrupt run-length");
}

}  // namespace
