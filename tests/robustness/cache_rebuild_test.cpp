// The two derived-data caches (decomposition tables, generated SPIR-V) must notice a truncated,
// corrupt, stale or foreign file and rebuild it, never trust it (docs/robustness.md).
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "io/temp_dir.h"
#include "render/isd_shader_source.h"
#include "render/isd_table.h"
#include "render/spirv_cache.h"
#include "sh/decomposition_table.h"

namespace isd::test {
namespace {

namespace fs = std::filesystem;

void truncateFile(const fs::path& path) { fs::resize_file(path, fs::file_size(path) / 2); }

void flipByte(const fs::path& path) {
  std::vector<uint8_t> bytes = readBytesFile(path);
  bytes[bytes.size() / 2] ^= 0x5a;
  writeBytesFile(path, bytes);
}

fs::path onlyFile(const fs::path& folder, const std::string& extension) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == extension) found.push_back(entry.path());
  EXPECT_EQ(found.size(), 1u) << "in " << folder;
  return found.empty() ? fs::path() : found[0];
}

TEST(SpirvCache, SealedRoundTripAndEveryCorruptionIsRejected) {
  const std::vector<uint32_t> spirv = {0x07230203u, 0x00010500u, 0, 12, 0, 42, 43};
  const std::vector<uint8_t> sealed = render::sealSpirv(7, spirv);
  ASSERT_EQ(render::unsealSpirv(sealed, 7), spirv);
  EXPECT_FALSE(render::unsealSpirv(sealed, 8)) << "another source's key";
  std::vector<uint8_t> cut(sealed.begin(), sealed.end() - 12);
  EXPECT_FALSE(render::unsealSpirv(cut, 7)) << "truncated";
  for (size_t i = 0; i < sealed.size(); ++i) {
    std::vector<uint8_t> corrupt = sealed;
    corrupt[i] ^= 0x01;
    EXPECT_FALSE(render::unsealSpirv(corrupt, 7)) << "byte " << i << " flipped";
  }
  std::vector<uint8_t> raw(spirv.size() * 4);
  std::memcpy(raw.data(), spirv.data(), raw.size());
  EXPECT_FALSE(render::unsealSpirv(raw, 7)) << "a bare SPIR-V file of the previous cache format";
}

TEST(SpirvCache, GeneratedShaderCacheIsRebuiltWhenTruncatedOrCorrupt) {
  TempDir dir;
  sh::ShCoefficientsRGB env(2, sh::Window::kHann);
  env.rgb[0] = {1.0, 0.5, 0.25};
  const render::GeneratedShader built = render::generatedIsdShader(env, dir.path());
  EXPECT_FALSE(built.from_cache);
  const fs::path file = onlyFile(dir.path(), ".spv");
  EXPECT_TRUE(render::generatedIsdShader(env, dir.path()).from_cache);
  for (auto damage : {truncateFile, flipByte}) {
    damage(file);
    const render::GeneratedShader rebuilt = render::generatedIsdShader(env, dir.path());
    EXPECT_FALSE(rebuilt.from_cache) << "a damaged cache file was trusted";
    EXPECT_EQ(rebuilt.spirv, built.spirv);
    EXPECT_TRUE(render::generatedIsdShader(env, dir.path()).from_cache) << "the cache was not rewritten";
  }
  EXPECT_EQ(folderEntries(dir.path()).size(), 1u) << "a temporary file was left behind";
}

class TableCache : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* previous = std::getenv("ISD_CACHE_DIR");
    if (previous) saved_ = previous;
    had_ = previous != nullptr;
    ::setenv("ISD_CACHE_DIR", dir_.path().c_str(), 1);
  }
  void TearDown() override {
    if (had_) ::setenv("ISD_CACHE_DIR", saved_.c_str(), 1);
    else ::unsetenv("ISD_CACHE_DIR");
  }
  std::string setupDescription() {
    render::IsdTableTiming timing;
    (void)render::makeIsdSetup(2, sh::ShCoefficientsRGB(2, sh::Window::kHann), render::IsdVariant::kGenerated,
                               sh::kDefaultUsage, &timing);
    return timing.description;
  }
  TempDir dir_;
  std::string saved_;
  bool had_ = false;
};

TEST_F(TableCache, TruncatedOrCorruptTableIsRebuiltAndRewritten) {
  EXPECT_EQ(setupDescription().rfind("built", 0), 0u);
  const fs::path file = onlyFile(dir_.path(), ".bin");
  EXPECT_NE(setupDescription().find("read from cache"), std::string::npos);
  sh::DecompositionTableParams params;
  params.lmax = 2;
  for (auto damage : {truncateFile, flipByte}) {
    damage(file);
    EXPECT_FALSE(sh::deserializeTable(readBytesFile(file), params)) << "the damage was not detected";
    EXPECT_NE(setupDescription().find("stale or corrupt; rebuilt"), std::string::npos);
    EXPECT_TRUE(sh::deserializeTable(readBytesFile(file), params)) << "the cache was not rewritten";
    EXPECT_NE(setupDescription().find("read from cache"), std::string::npos);
  }
  EXPECT_EQ(folderEntries(dir_.path()).size(), 1u) << "a temporary file was left behind";
}

}  // namespace
}  // namespace isd::test
