// Bad input through the real `isd render` executable: a message naming the file and the problem,
// the documented exit code, no crash, no hang (each run has a time limit), no output file written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace isd::test {
namespace {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code;
  std::string output;
};

fs::path scratchDir() {
  fs::path dir = fs::temp_directory_path() / ("isd_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

RunResult runIsd(const std::string& arguments, const std::string& environment = "") {
  fs::path log = scratchDir() / "log.txt";
  std::string command = environment + " timeout 120 " + std::string(ISD_BINARY_DIR) + "/isd " + arguments + " > " +
                        log.string() + " 2>&1";
  int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

void writeFile(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

class CliErrors : public ::testing::Test {
 protected:
  fs::path dir = scratchDir();
  fs::path out_exr = dir / "never.exr";
  std::string outputs() const { return " --width 32 --height 24 --out " + out_exr.string(); }
  void TearDown() override { EXPECT_FALSE(fs::exists(out_exr)) << "a failed run must not write its output"; }
};

TEST_F(CliErrors, MissingSceneFile) {
  RunResult run = runIsd("render --scene " + (dir / "missing.gltf").string() + outputs());
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("missing.gltf"), std::string::npos) << run.output;
}

TEST_F(CliErrors, InvalidJsonScene) {
  writeFile(dir / "broken.gltf", "{ \"asset\": { \"version\": \"2.0\" ");
  RunResult run = runIsd("render --scene " + (dir / "broken.gltf").string() + outputs());
  EXPECT_EQ(run.exit_code, 4) << run.output;
  EXPECT_NE(run.output.find("broken.gltf"), std::string::npos) << run.output;
}

TEST_F(CliErrors, EnvmapThatIsNotAnImage) {
  writeFile(dir / "text.hdr", "this is not an image");
  RunResult run = runIsd("render --env " + (dir / "text.hdr").string() + outputs());
  EXPECT_EQ(run.exit_code, 5) << run.output;
  EXPECT_NE(run.output.find("text.hdr"), std::string::npos) << run.output;
}

TEST_F(CliErrors, ZeroNegativeAndHugeSizes) {
  for (const char* size : {"--width 0 --height 24", "--width -5 --height 24", "--width 32 --height 100000",
                           "--width abc --height 24"}) {
    RunResult run = runIsd(std::string("render ") + size + " --out " + out_exr.string());
    EXPECT_EQ(run.exit_code, 2) << size << ": " << run.output;
    EXPECT_NE(run.output.find("--width"), std::string::npos) << run.output;
  }
}

TEST_F(CliErrors, UnknownFlagAndMethod) {
  EXPECT_EQ(runIsd("render --colour red" + outputs()).exit_code, 2);
  EXPECT_EQ(runIsd("render --method magic" + outputs()).exit_code, 2);
}

TEST_F(CliErrors, BadFootprintOption) {
  for (const char* option : {"--method isd --footprint 3x", "--method none --footprint 2x"}) {
    RunResult run = runIsd(std::string("render ") + option + outputs());
    EXPECT_EQ(run.exit_code, 2) << option << ": " << run.output;
    EXPECT_NE(run.output.find("--footprint"), std::string::npos) << run.output;
  }
}

// Checked before the scene is loaded or anything rendered: a reference render takes minutes.
TEST_F(CliErrors, UnwritableOutputFailsBeforeRendering) {
  writeFile(dir / "a_file", "x");
  const std::string target = (dir / "a_file" / "out.exr").string();
  RunResult run = runIsd("render --method ssaa --ssaa 16 --width 32 --height 24 --out " + target);
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("cannot write '" + target + "'"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("scene:"), std::string::npos) << "the scene was loaded first: " << run.output;
  RunResult png = runIsd("render --width 32 --height 24 --out " + out_exr.string() + " --png " + target);
  EXPECT_EQ(png.exit_code, 3) << png.output;
  EXPECT_NE(png.output.find(target), std::string::npos) << png.output;
}

TEST_F(CliErrors, BadIsdDirectionsOption) {
  for (const char* option : {"--method isd --isd-directions fibonacci", "--method none --isd-directions general"}) {
    RunResult run = runIsd(std::string("render ") + option + outputs());
    EXPECT_EQ(run.exit_code, 2) << option << ": " << run.output;
    EXPECT_NE(run.output.find("--isd-directions"), std::string::npos) << run.output;
  }
}

TEST_F(CliErrors, BadFmaPeakOptions) {
  for (const char* option : {"--seconds 0", "--seconds 11", "--trials 0", "--threads -1", "--lanes 8",
                             "--device llvmpipe"}) {
    RunResult run = runIsd(std::string("fma-peak ") + option);
    EXPECT_EQ(run.exit_code, 2) << option << ": " << run.output;
    EXPECT_NE(run.output.find(std::string(option).substr(0, std::string(option).find(' '))), std::string::npos)
        << run.output;
  }
}

TEST_F(CliErrors, FmaPeakReportsEveryWidthAndThePeak) {
  RunResult run = runIsd("fma-peak --seconds 0.01 --trials 1 --vulkan");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("128-bit"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("FMA peak: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("compute shader on "), std::string::npos) << run.output;
}

TEST_F(CliErrors, NoVulkanDeviceNamesThePackage) {
  RunResult run = runIsd("render" + outputs(), "VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json");
  EXPECT_EQ(run.exit_code, 6) << run.output;
  EXPECT_NE(run.output.find("mesa-vulkan-drivers"), std::string::npos) << run.output;
}

TEST_F(CliErrors, NoMatchingDeviceName) {
  RunResult run = runIsd("render --device NoSuchGpu" + outputs());
  EXPECT_EQ(run.exit_code, 6) << run.output;
  EXPECT_NE(run.output.find("NoSuchGpu"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace isd::test
