// `isd view` end to end, through the real executable:
//   ViewNoDisplay: without a display it fails at once with exit 6 and a message saying what to do;
//   ViewUnderXvfb: under `xvfb-run -a` it opens the window, draws N frames, writes the screenshot
//   and exits 0, and the screenshot equals `isd render` of the same camera and method.
// Tolerance of the comparison: the viewer renders with the same Renderer, inputs and device as
// `isd render`, so the images are expected to be bit-identical (measured: 0 difference). The
// bound of 1e-5 on any linear channel only forgives a driver that orders floating-point work
// differently from one process to the next; a wrong camera, size or method differs by far more
// (a one-pixel camera shift changes edge pixels by > 0.1).
// The xvfb cases are a separate ctest entry started with --require-xvfb: main() returns 77
// (ctest SKIP_RETURN_CODE) when xvfb-run is missing, so they never pass silently.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "core/image.h"
#include "io/image_write.h"

namespace isd::test {
namespace {

namespace fs = std::filesystem;

constexpr float kTolerance = 1e-5f;

struct Finished {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line with a time limit (a hung viewer fails the test instead of blocking it).
Finished runCommand(const std::string& command) {
  const std::string line = "timeout 300 " + command + " 2>&1";
  Finished finished;
  FILE* pipe = ::popen(line.c_str(), "r");
  if (!pipe) return finished;
  std::array<char, 4096> chunk;
  while (size_t n = std::fread(chunk.data(), 1, chunk.size(), pipe)) finished.output.append(chunk.data(), n);
  const int status = ::pclose(pipe);
  finished.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return finished;
}

std::string isdBinary() { return std::string(ISD_BINARY_DIR) + "/isd"; }

fs::path outputDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("isd_view_test_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

// Largest difference of any channel over columns [x0, x1) of both images.
float maxDifference(const ImageRGB& a, const ImageRGB& b, int x0, int x1) {
  float worst = 0.0f;
  for (int y = 0; y < a.height; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(a.at(x, y)[c] - b.at(x, y)[c]));
  return worst;
}

// `isd render` of the same view as the viewer's first frame, read back.
ImageRGB renderHeadless(const fs::path& dir, const std::string& method, const std::string& size) {
  const fs::path exr = dir / ("render_" + method + ".exr");
  Finished run = runCommand(isdBinary() + " render --method " + method + " " + size + " --out " + exr.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return io::readExr(exr);
}

TEST(ViewNoDisplay, FailsWithAClearMessage) {
  Finished run = runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + isdBinary() + " view --width 64 --height 48");
  EXPECT_EQ(run.exit_code, 6) << run.output;
  EXPECT_NE(run.output.find("no display"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("xvfb-run"), std::string::npos) << run.output;
}

TEST(ViewNoDisplay, UnreachableDisplayFailsWithAClearMessage) {
  Finished run = runCommand("env -u WAYLAND_DISPLAY DISPLAY=:4711 " + isdBinary() + " view --width 64 --height 48");
  EXPECT_EQ(run.exit_code, 6) << run.output;
  EXPECT_NE(run.output.find("cannot open the display ':4711'"), std::string::npos) << run.output;
}

class ViewUnderXvfb : public ::testing::TestWithParam<const char*> {};

TEST_P(ViewUnderXvfb, ScreenshotEqualsIsdRender) {
  const std::string method = GetParam();
  const fs::path dir = outputDir(method);
  const std::string size = method == std::string("isd") ? "--width 160 --height 120" : "--width 320 --height 240";
  const fs::path exr = dir / "view.exr", png = dir / "view.png";
  Finished view = runCommand("xvfb-run -a " + isdBinary() + " view --method " + method + " " + size +
                             " --screenshot-after 3 --out " + exr.string() + " --png " + png.string());
  ASSERT_EQ(view.exit_code, 0) << view.output;
  EXPECT_NE(view.output.find("3 frame(s) drawn"), std::string::npos) << view.output;
  ASSERT_TRUE(fs::exists(png)) << view.output;
  const ImageRGB shown = io::readExr(exr);
  const ImageRGB rendered = renderHeadless(dir, method, size);
  ASSERT_EQ(shown.width, rendered.width);
  ASSERT_EQ(shown.height, rendered.height);
  EXPECT_LE(maxDifference(shown, rendered, 0, shown.width), kTolerance);
}

INSTANTIATE_TEST_SUITE_P(Methods, ViewUnderXvfb, ::testing::Values("none", "isd", "fxaa"));

TEST(ViewUnderXvfbSplit, HalvesAreTheTwoMethods) {
  const fs::path dir = outputDir("split");
  const std::string size = "--width 160 --height 120";
  const fs::path exr = dir / "view.exr", window_png = dir / "window.png";
  Finished view = runCommand("xvfb-run -a " + isdBinary() + " view --method isd --compare none --divider 0.25 " +
                             size + " --magnifier 40,60 --screenshot-after 2 --out " + exr.string() + " --png " +
                             (dir / "view.png").string() + " --window-png " + window_png.string());
  ASSERT_EQ(view.exit_code, 0) << view.output;
  EXPECT_TRUE(fs::exists(window_png)) << view.output;
  const ImageRGB shown = io::readExr(exr);
  const int divider = 40;  // 0.25 of 160 columns
  EXPECT_LE(maxDifference(shown, renderHeadless(dir, "isd", size), 0, divider), kTolerance);
  EXPECT_LE(maxDifference(shown, renderHeadless(dir, "none", size), divider, shown.width), kTolerance);
}

bool xvfbRunAvailable() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

}  // namespace
}  // namespace isd::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--require-xvfb") == 0 && !isd::test::xvfbRunAvailable()) {
      std::printf("SKIPPED: xvfb-run is not installed (Debian: apt-get install xvfb xauth); "
                  "the viewer tests need a virtual X display\n");
      return 77;
    }
  return RUN_ALL_TESTS();
}
