// The derived-data cache (src/render/derived_cache.h): a blob round-trips; a truncated, flipped,
// re-versioned or wrongly-kinded file reads as a miss; a cached E_L equals the one built directly
// and the second call reuses it; --lmax auto's degree rule.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "content/default_envmap.h"
#include "render/derived_cache.h"
#include "sh/sh_coefficients.h"

namespace isd::render {
namespace {

std::filesystem::path scratch(const std::string& name) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("isd_cache_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::vector<uint8_t> fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeBytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

TEST(DerivedCache, BlobRoundTripAndEveryCorruptionIsAMiss) {
  const std::filesystem::path path = scratch("blob.bin");
  const std::vector<uint8_t> payload = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  ASSERT_TRUE(writeCacheBlob(path, "kind-a", payload));
  ASSERT_EQ(readCacheBlob(path, "kind-a"), payload);
  EXPECT_FALSE(readCacheBlob(path, "kind-b"));  // another kind under the same name
  const std::vector<uint8_t> good = fileBytes(path);
  for (size_t cut : {size_t(0), size_t(5), good.size() - 1}) {  // truncated anywhere
    writeBytes(path, std::vector<uint8_t>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut)));
    EXPECT_FALSE(readCacheBlob(path, "kind-a")) << cut;
  }
  std::vector<uint8_t> flipped = good;
  ASSERT_GT(flipped.size(), payload.size());  // header and payload (and tells GCC back() exists)
  flipped.back() ^= 0x40;  // a payload bit: the checksum catches it
  writeBytes(path, flipped);
  EXPECT_FALSE(readCacheBlob(path, "kind-a"));
  std::vector<uint8_t> version = good;
  version[8] += 1;  // the format version follows the 8-byte magic
  writeBytes(path, version);
  EXPECT_FALSE(readCacheBlob(path, "kind-a"));
  EXPECT_FALSE(readCacheBlob(scratch("missing.bin"), "kind-a"));
}

TEST(DerivedCache, BandLimitedEnvIsReusedAndIdentical) {
  setenv("ISD_CACHE_DIR", scratch("dir").c_str(), 1);
  std::filesystem::remove_all(scratch("dir"));
  const ImageRGB envmap = content::makeDefaultEnvmap(256);
  const uint64_t key = envmapKey(envmap);
  CacheReport first, second;
  const BandLimitedEnv built = cachedBandLimitedEnv(envmap, key, 6, sh::Window::kHann, &first);
  const BandLimitedEnv reused = cachedBandLimitedEnv(envmap, key, 6, sh::Window::kHann, &second);
  const BandLimitedEnv direct = makeBandLimitedEnv(envmap, 6, sh::Window::kHann);
  EXPECT_FALSE(first.reused);
  EXPECT_TRUE(second.reused) << second.text;
  EXPECT_EQ(reused.coefficients.rgb, direct.coefficients.rgb);
  EXPECT_EQ(reused.image.texels, direct.image.texels);
  EXPECT_EQ(built.image.texels, direct.image.texels);
  // Another window or degree, or other texels, is another key.
  CacheReport other;
  cachedBandLimitedEnv(envmap, key, 6, sh::Window::kNone, &other);
  EXPECT_FALSE(other.reused);
  ImageRGB changed = envmap;
  changed.texels[100] += 1.0f;
  EXPECT_NE(envmapKey(changed), key);
  // A corrupt cache file is rebuilt, and says so.
  for (const auto& entry : std::filesystem::directory_iterator(scratch("dir"))) {
    std::vector<uint8_t> bytes = fileBytes(entry.path());
    bytes[bytes.size() / 2] ^= 1;
    writeBytes(entry.path(), bytes);
  }
  CacheReport rebuilt;
  const BandLimitedEnv again = cachedBandLimitedEnv(envmap, key, 6, sh::Window::kHann, &rebuilt);
  EXPECT_FALSE(rebuilt.reused);
  EXPECT_NE(rebuilt.text.find("rebuilt"), std::string::npos) << rebuilt.text;
  EXPECT_EQ(again.image.texels, direct.image.texels);
  unsetenv("ISD_CACHE_DIR");
}

TEST(DerivedCache, SmallestDegreeWithinTolerance) {
  // Band energies 50, 30, 10, 6, 4 of a total 100 (nothing above band 4).
  const std::vector<double> bands = {50, 30, 10, 6, 4};
  EXPECT_EQ(sh::smallestDegreeWithin(bands, 100, 0.20, 30), 1);   // drops 20
  EXPECT_EQ(sh::smallestDegreeWithin(bands, 100, 0.10, 30), 2);   // drops 10
  EXPECT_EQ(sh::smallestDegreeWithin(bands, 100, 0.05, 30), 3);   // drops 4
  EXPECT_EQ(sh::smallestDegreeWithin(bands, 100, 0.05, 2), 2);    // capped
  EXPECT_EQ(sh::smallestDegreeWithin(bands, 200, 0.05, 30), 30);  // half the energy is above band 4
}

}  // namespace
}  // namespace isd::render
