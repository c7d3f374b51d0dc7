// The SH command-line layer: coefficient JSON (round trip and every rejection names the file),
// and `isd sh project` / `isd sh reconstruct` end to end through the real binary.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/image_write.h"
#include "sh/residual_share.h"
#include "sh/sh_projection.h"
#include "sh_cli/coeffs_json.h"

namespace isd::sh_cli {
namespace {

sh::ShCoefficientsRGB randomCoefficients(int lmax) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  sh::ShCoefficientsRGB c(lmax, sh::Window::kLanczos);
  for (auto& rgb : c.rgb)
    for (double& v : rgb) v = uniform(rng);
  c.rgb[0] = {5.0, 5.0, 5.0};
  return c;
}

TEST(CoefficientJson, RoundTripsExactly) {
  const sh::ShCoefficientsRGB c = randomCoefficients(7);
  const sh::ShCoefficientsRGB back = coefficientsFromJson(coefficientsToJson(c), "mem.json");
  EXPECT_EQ(back.lmax, 7);
  EXPECT_EQ(back.window, sh::Window::kLanczos);
  EXPECT_EQ(back.rgb, c.rgb);  // 17 significant digits: bit-exact doubles
}

// Every malformed input is isd::Error(kBadEnvmap) whose message starts with the file name.
TEST(CoefficientJson, RejectsBadFilesNamingThem) {
  const std::string good = coefficientsToJson(randomCoefficients(1));
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  const std::vector<std::string> bad = {
      "not json at all",
      "[1, 2, 3]",
      replaced("\"lmax\": 1", "\"lmax\": 2"),                 // wrong count for lmax
      replaced("\"lmax\": 1", "\"lmax\": 1.5"),               // non-integer lmax
      replaced("\"lmax\": 1", "\"lmax\": -1"),
      replaced("\"window\": \"lanczos\"", "\"window\": \"box\""),
      replaced("no Condon-Shortley phase", "Condon-Shortley phase"),
      replaced("5.0", "NaN"),                                 // not JSON
      replaced("5.0", "1e999"),                               // overflows to inf
      replaced("5.0", "\"5\""),                               // string, not number
      replaced("\"coefficients\"", "\"coefs\""),              // missing key
  };
  for (const std::string& text : bad) {
    try {
      coefficientsFromJson(text, "scene/env.json");
      ADD_FAILURE() << "accepted: " << text.substr(0, 120);
    } catch (const isd::Error& error) {
      EXPECT_EQ(error.code(), isd::ExitCode::kBadEnvmap);
      EXPECT_EQ(std::string(error.what()).rfind("scene/env.json", 0), 0u) << error.what();
    }
  }
}

std::filesystem::path isdBinary() { return std::filesystem::path(ISD_BINARY_DIR) / "isd"; }

std::filesystem::path scratchDir() {
  const std::filesystem::path dir = std::filesystem::path(ISD_BINARY_DIR) / "tests_tmp" / "sh_cli";
  std::filesystem::create_directories(dir);
  return dir;
}

int run(const std::string& arguments) {
  const std::string command = isdBinary().string() + " " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// project(EXR of a band-limited map) returns its coefficients; reconstruct returns the map.
TEST(ShCommands, ProjectAndReconstructEndToEnd) {
  if (!std::filesystem::exists(isdBinary())) GTEST_SKIP() << "isd binary not built at " << isdBinary();
  const std::filesystem::path dir = scratchDir();
  sh::ShCoefficientsRGB c = randomCoefficients(6);
  c.window = sh::Window::kNone;
  c.rgb[0] = {60.0, 60.0, 60.0};  // keep every texel positive: the loader clamps negatives to 0
  const ImageRGB map = sh::reconstructEquirect(c, 64, 32);
  for (float v : map.texels) ASSERT_GT(v, 0.0f);
  io::writeExr(dir / "map.exr", map);
  ASSERT_EQ(run("sh project --env " + (dir / "map.exr").string() + " --lmax 6 --window none --out " +
                (dir / "c.json").string()), 0);
  const sh::ShCoefficientsRGB projected = readCoefficientsFile(dir / "c.json");
  ASSERT_EQ(projected.lmax, 6);
  for (size_t i = 0; i < c.rgb.size(); ++i)
    for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(projected.rgb[i][ch], c.rgb[i][ch], 1e-4);  // float EXR texels of ~20: 2e-6 each
  ASSERT_EQ(run("sh reconstruct --coeffs " + (dir / "c.json").string() + " --width 64 --height 32 --out " +
                (dir / "back.exr").string()), 0);
  const ImageRGB back = io::readExr(dir / "back.exr");
  ASSERT_EQ(back.width, 64);
  for (size_t i = 0; i < map.texels.size(); ++i) ASSERT_NEAR(back.texels[i], map.texels[i], 1e-3);
  // The default window is Hann and is recorded in the file.
  ASSERT_EQ(run("sh project --env " + (dir / "map.exr").string() + " --lmax 6 --out " + (dir / "h.json").string()), 0);
  EXPECT_EQ(readCoefficientsFile(dir / "h.json").window, sh::Window::kHann);
}

TEST(ShCommands, ExitCodesForBadInput) {
  if (!std::filesystem::exists(isdBinary())) GTEST_SKIP() << "isd binary not built at " << isdBinary();
  const std::filesystem::path dir = scratchDir();
  { std::ofstream(dir / "broken.json") << "{\"lmax\": 3"; }
  EXPECT_EQ(run("sh project --lmax 4 --out x.json"), 2);                       // missing --env
  EXPECT_EQ(run("sh project --env x.exr --lmax 4 --window hamming --out x.json"), 2);
  EXPECT_EQ(run("sh frobnicate"), 2);
  EXPECT_EQ(run("sh reconstruct --coeffs " + (dir / "missing.json").string() + " --width 8 --height 4 --out o.exr"), 3);
  EXPECT_EQ(run("sh reconstruct --coeffs " + (dir / "broken.json").string() + " --width 8 --height 4 --out o.exr"), 5);
  EXPECT_EQ(run("sh reconstruct --coeffs " + (dir / "broken.json").string() + " --width 0 --height 4 --out o.exr"), 2);
}

// residual-share on a map band-limited at L = 6: the residual above L = 6 is empty (unwindowed),
// and above L = 3 it is the share of bands 4..6 computed from the coefficients the map was made of.
TEST(ShCommands, ResidualShareEndToEnd) {
  if (!std::filesystem::exists(isdBinary())) GTEST_SKIP() << "isd binary not built at " << isdBinary();
  const std::filesystem::path dir = scratchDir();
  sh::ShCoefficientsRGB c = randomCoefficients(6);
  c.window = sh::Window::kNone;
  c.rgb[0] = {60.0, 60.0, 60.0};
  io::writeExr(dir / "share_map.exr", sh::reconstructEquirect(c, 128, 64));
  const std::string command = isdBinary().string() + " sh residual-share --env " + (dir / "share_map.exr").string() +
                              " --window none --degrees 3,6 --widths 0.1 --spectrum-lmax 20 > " +
                              (dir / "share.json").string();
  ASSERT_EQ(std::system(command.c_str()), 0);
  const nlohmann::json out = nlohmann::json::parse(std::ifstream(dir / "share.json"));
  ASSERT_EQ(out["shares"].size(), 2u);
  const std::vector<double> g = sh::isotropicGaussianAttenuation(0.1, 6);
  const std::vector<double> energy = sh::luminanceBandEnergy(c);
  double above = 0.0, total = 0.0;
  for (int l = 0; l <= 6; ++l) (l > 3 ? above : total) += g[l] * g[l] * energy[l];
  total += above;
  EXPECT_EQ(out["shares"][0]["lmax"], 3);
  EXPECT_NEAR(out["shares"][0]["share"].get<double>(), above / total, 1e-6 * above / total);
  EXPECT_LT(out["shares"][1]["share"].get<double>(), 1e-9);  // float texels: bands above 6 at rounding level
  EXPECT_EQ(run("sh residual-share --env " + (dir / "share_map.exr").string() + " --degrees 2.5"), 2);
  EXPECT_EQ(run("sh residual-share --env " + (dir / "share_map.exr").string() + " --widths 0"), 2);
  EXPECT_EQ(run("sh residual-share --env " + (dir / "missing.exr").string()), 3);
  io::writeExr(dir / "black.exr", ImageRGB(128, 64));
  EXPECT_EQ(run("sh residual-share --env " + (dir / "black.exr").string() + " --degrees 5,10"), 5);
}

}  // namespace
}  // namespace isd::sh_cli
