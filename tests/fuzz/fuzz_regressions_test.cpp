// Replays every input kept under tests/fuzz/regressions/<target>/ (inputs that once crashed,
// hung, leaked or tripped a sanitizer in a fuzz target) through the same parser, in the normal
// build: each must now load or fail with a clean isd::Error. The project-made seeds are replayed
// too and must load: a seed that stops parsing means the fuzzers no longer reach deep code.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "core/error.h"
#include "fuzz/fuzz_parsers.h"
#include "fuzz/fuzz_seeds.h"

namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Any exception other than isd::Error escapes and fails the test (as would a crash).
void expectCleanOutcome(const std::string& target, const std::vector<uint8_t>& bytes, const std::string& name) {
  SCOPED_TRACE(target + "/" + name);
  try {
    isd::fuzz::parseAs(target, bytes);
  } catch (const isd::Error& error) {
    EXPECT_NE(error.code(), isd::ExitCode::kInternal) << error.what();
  }
}

TEST(FuzzRegressions, EveryKeptInputFailsCleanlyOrLoads) {
  const fs::path root = fs::path(ISD_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  ASSERT_TRUE(fs::is_directory(root)) << root;
  int replayed = 0;
  for (const std::string& target : isd::fuzz::targetNames()) {
    const fs::path folder = root / target;
    if (!fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
      expectCleanOutcome(target, readAll(entry.path()), entry.path().filename().string());
      ++replayed;
    }
  }
  for (const auto& entry : fs::directory_iterator(root))
    if (entry.is_directory()) {
      const std::string name = entry.path().filename().string();
      const auto& names = isd::fuzz::targetNames();
      EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << "folder names no fuzz target: " << name;
    }
  std::printf("replayed %d kept fuzz inputs\n", replayed);
}

TEST(FuzzRegressions, ProjectSeedsParse) {
  const std::vector<isd::fuzz::Seed> seeds = isd::fuzz::makeFuzzSeeds();
  for (const std::string& target : isd::fuzz::targetNames()) {
    int count = 0;
    for (const isd::fuzz::Seed& seed : seeds) count += seed.target == target ? 1 : 0;
    EXPECT_GT(count, 0) << "no seed for target " << target;
  }
  for (const isd::fuzz::Seed& seed : seeds) {
    // The external-buffer seed is meant to fail (its buffer is absent), with kFileAccess.
    if (seed.name.find("external_buffer") != std::string::npos) {
      try {
        isd::fuzz::parseAs(seed.target, seed.bytes);
        ADD_FAILURE() << seed.name << " loaded although its buffer is missing";
      } catch (const isd::Error& error) {
        EXPECT_EQ(error.code(), isd::ExitCode::kFileAccess) << error.what();
      }
      continue;
    }
    EXPECT_NO_THROW(isd::fuzz::parseAs(seed.target, seed.bytes)) << seed.target << "/" << seed.name;
  }
}

}  // namespace
