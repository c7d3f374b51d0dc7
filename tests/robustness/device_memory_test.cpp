// Requests beyond the device-memory budget (gpu/memory_budget.h) fail up front with kDeviceLimit
// (exit 7) and a message with the numbers, never with VK_ERROR_OUT_OF_DEVICE_MEMORY or the OOM
// killer, and write no output.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "gpu/context.h"
#include "gpu/memory_budget.h"
#include "io/temp_dir.h"

namespace isd::test {
namespace {

namespace fs = std::filesystem;

struct IsdRun {
  int exit_code;
  std::string output;
};

IsdRun runIsd(const TempDir& dir, const std::string& environment, const std::string& arguments) {
  const fs::path log = dir / "log.txt";
  const std::string command = environment + " timeout 300 " + std::string(ISD_BINARY_DIR) + "/isd " + arguments +
                              " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

TEST(DeviceMemory, SmallBudgetFailsCleanlyBeforeAllocating) {
  TempDir dir;
  const fs::path out = dir / "never.exr";
  const IsdRun run = runIsd(dir, "ISD_DEVICE_MEMORY_BUDGET_MB=4",
                         "render --method none --width 640 --height 480 --out " + out.string());
  EXPECT_EQ(run.exit_code, 7) << run.output;
  EXPECT_NE(run.output.find("device memory"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("640x480"), std::string::npos) << "the up-front estimate should name the request\n"
                                                            << run.output;
  EXPECT_EQ(run.output.find("VK_ERROR"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(DeviceMemory, SameRequestFitsTheRealBudget) {
  TempDir dir;
  const fs::path out = dir / "small.exr";
  const IsdRun run = runIsd(dir, "", "render --method none --width 64 --height 48 --out " + out.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(DeviceMemory, MalformedBudgetVariableIsAUsageError) {
  TempDir dir;
  const IsdRun run = runIsd(dir, "ISD_DEVICE_MEMORY_BUDGET_MB=lots", "render --method none --width 32 --height 24 --out " +
                                                                      (dir / "x.exr").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("ISD_DEVICE_MEMORY_BUDGET_MB"), std::string::npos) << run.output;
}

// The largest resolution the documented limit allows, with every pass: ~48 GB of images, more
// than this machine's device heap, so it must be refused with the numbers, not attempted.
TEST(DeviceMemory, HugeResolutionIsRefusedAgainstTheRealHeap) {
  uint64_t budget = 0;
  {
    gpu::ContextOptions options;
    options.quiet = true;
    gpu::Context context(options);
    budget = gpu::deviceMemoryBudgetBytes(context.memoryProperties());
  }
  const uint64_t needed = uint64_t{16384} * 16384 * 180;
  if (budget >= needed) GTEST_SKIP() << "this device's budget (" << gpu::formatMiB(budget) << ") would fit it";
  TempDir dir;
  const fs::path out = dir / "never.exr";
  const IsdRun run = runIsd(dir, "", "render --method isd --lmax 4 --width 16384 --height 16384 --out " + out.string());
  EXPECT_EQ(run.exit_code, 7) << run.output;
  EXPECT_NE(run.output.find("16384x16384"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("device memory"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace isd::test
