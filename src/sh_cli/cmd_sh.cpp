// `isd sh project|reconstruct|directions|residual-share`: the command-line face of the SH core.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/args.h"
#include "app/commands.h"
#include "core/error.h"
#include "io/envmap_io.h"
#include "io/atomic_file.h"
#include "io/image_write.h"
#include "sh/residual_share.h"
#include "sh/sh_projection.h"
#include "sh_cli/coeffs_json.h"
#include "sh/directions.h"
#include "sh_cli/direction_generator.h"

namespace isd::app {
namespace {

constexpr const char* kShUsage =
    "usage:\n"
    "  isd sh project --env FILE --lmax L [--window none|hann|lanczos] [--rule fejer|area]\n"
    "                 [--threads N] --out coeffs.json\n"
    "      SH coefficients of an equirect EXR/HDR envmap (window default: hann; rule default:\n"
    "      fejer, exact for band-limited maps; area = texel solid angle).\n"
    "  isd sh reconstruct --coeffs coeffs.json --width W --height H --out E_L.exr\n"
    "      the equirect image of the band-limited envmap the coefficients describe.\n"
    "  isd sh directions --out FILE.inc [--seed S] [--iterations N] [--threads T]\n"
    "      regenerate the shipped optimised direction sets (src/sh/direction_data.inc).\n"
    "  isd sh residual-share --env FILE [--window hann] [--degrees 5,7,10,15,20,30]\n"
    "                 [--widths 0.05,0.1,0.2] [--spectrum-lmax 120]\n"
    "      JSON: for each L and footprint width sigma (rad), the share of the envmap's luminance\n"
    "      energy that the residual E - E_L keeps through an isotropic Gaussian of width sigma (the\n"
    "      spectrum stops at --spectrum-lmax or at the bands the envmap's size holds).\n";

// Degrees the commands accept: L = 200 already means 40k coefficients per channel and an envmap
// of at least 401 x 201 texels; the library itself goes to sh::kMaxDegree.
constexpr int kMaxCommandDegree = 200;
constexpr int kMaxImageSide = 16384;

int requirePositive(const Args& args, const std::string& flag, int upper) {
  if (!args.get(flag)) throw Error(ExitCode::kUsage, "--" + flag + " is required");
  const int value = args.getInt(flag, 0);
  if (value <= 0 || value > upper)
    throw Error(ExitCode::kUsage, "--" + flag + " must be in [1, " + std::to_string(upper) + "]");
  return value;
}

std::string requireString(const Args& args, const std::string& flag) {
  const auto value = args.get(flag);
  if (!value || value->empty()) throw Error(ExitCode::kUsage, "--" + flag + " is required");
  return *value;
}

int runProject(const Words& words) {
  const Args args(words, {"env", "lmax", "window", "rule", "threads", "out"});
  const std::string env_path = requireString(args, "env");
  const std::string out_path = requireString(args, "out");
  io::checkWritable(out_path);
  if (!args.get("lmax")) throw Error(ExitCode::kUsage, "--lmax is required");
  const int lmax = args.getInt("lmax", 0);
  if (lmax < 0 || lmax > kMaxCommandDegree)
    throw Error(ExitCode::kUsage, "--lmax must be in [0, " + std::to_string(kMaxCommandDegree) + "]");
  const sh::Window window = sh::parseWindow(args.getString("window", sh::windowName(sh::kDefaultWindow)));
  const std::string rule_name = args.getString("rule", "fejer");
  if (rule_name != "fejer" && rule_name != "area")
    throw Error(ExitCode::kUsage, "--rule must be fejer or area, not '" + rule_name + "'");
  const int threads = args.getInt("threads", 0);
  if (threads < 0 || threads > 64) throw Error(ExitCode::kUsage, "--threads must be in [0, 64]");

  const ImageRGB envmap = io::loadEnvmap(env_path);
  if (envmap.width < 2 * lmax + 1 || envmap.height < 2 * lmax + 1)
    std::fprintf(stderr, "isd sh project: warning: %dx%d is below 2L+1 = %d texels per side; "
                 "high bands alias\n", envmap.width, envmap.height, 2 * lmax + 1);
  const auto start = std::chrono::steady_clock::now();
  const sh::ShCoefficientsRGB raw = sh::projectEquirect(
      envmap, lmax, rule_name == "area" ? sh::RowQuadrature::kArea : sh::RowQuadrature::kFejer, threads);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sh_cli::writeCoefficientsFile(out_path, sh::applyWindow(raw, window));
  std::printf("projected %s (%dx%d) to L = %d (%d coefficients, window %s, rule %s) in %.3f s -> %s\n",
              env_path.c_str(), envmap.width, envmap.height, lmax, sh::shCount(lmax), sh::windowName(window),
              rule_name.c_str(), seconds, out_path.c_str());
  return 0;
}

int runReconstruct(const Words& words) {
  const Args args(words, {"coeffs", "width", "height", "out"});
  const std::string coeffs_path = requireString(args, "coeffs");
  const std::string out_path = requireString(args, "out");
  io::checkWritable(out_path);
  const int width = requirePositive(args, "width", kMaxImageSide);
  const int height = requirePositive(args, "height", kMaxImageSide);
  const sh::ShCoefficientsRGB coefficients = sh_cli::readCoefficientsFile(coeffs_path);
  io::writeExr(out_path, sh::reconstructEquirect(coefficients, width, height));
  std::printf("reconstructed L = %d (window %s) to %dx%d -> %s\n", coefficients.lmax,
              sh::windowName(coefficients.window), width, height, out_path.c_str());
  return 0;
}

int runDirections(const Words& words) {
  const Args args(words, {"seed", "iterations", "threads", "out"});
  const std::string out_path = requireString(args, "out");
  io::checkWritable(out_path);
  const int seed = args.getInt("seed", static_cast<int>(sh::kShippedDirectionSeed));
  const int iterations = args.getInt("iterations", sh::kShippedPolishIterations);
  const int threads = args.getInt("threads", 2);
  if (seed < 0 || iterations < 0 || threads < 1 || threads > 64)
    throw Error(ExitCode::kUsage, "--seed and --iterations must be >= 0, --threads in [1, 64]");
  sh_cli::writeDirectionData(out_path, static_cast<uint64_t>(seed), iterations, threads);
  return 0;
}

// "5,7,10" -> {5, 7, 10}; every value within [lo, hi].
std::vector<double> numberList(const Args& args, const std::string& flag, const std::string& fallback, double lo,
                               double hi) {
  std::vector<double> values;
  const std::string text = args.getString(flag, fallback);
  for (size_t start = 0; start <= text.size();) {
    const size_t end = std::min(text.find(',', start), text.size());
    char* stop = nullptr;
    const std::string item = text.substr(start, end - start);
    const double value = std::strtod(item.c_str(), &stop);
    if (item.empty() || *stop != '\0' || !(value >= lo && value <= hi))
      throw Error(ExitCode::kUsage, "--" + flag + " takes numbers in [" + std::to_string(lo) + ", " +
                                        std::to_string(hi) + "] separated by commas, not '" + text + "'");
    values.push_back(value);
    start = end + 1;
  }
  return values;
}

int runResidualShare(const Words& words) {
  const Args args(words, {"env", "window", "degrees", "widths", "spectrum-lmax"});
  const std::string env_path = requireString(args, "env");
  const sh::Window window = sh::parseWindow(args.getString("window", sh::windowName(sh::kDefaultWindow)));
  const int requested_lmax = args.getInt("spectrum-lmax", 120);
  if (requested_lmax < 2 || requested_lmax > kMaxCommandDegree)
    throw Error(ExitCode::kUsage, "--spectrum-lmax must be in [2, " + std::to_string(kMaxCommandDegree) + "]");
  const std::vector<double> degrees = numberList(args, "degrees", "5,7,10,15,20,30", 1, requested_lmax - 1);
  const std::vector<double> widths = numberList(args, "widths", "0.05,0.1,0.2", 1e-3, 3.14159);
  for (double degree : degrees)
    if (degree != std::floor(degree)) throw Error(ExitCode::kUsage, "--degrees takes whole numbers");
  const ImageRGB envmap = io::loadEnvmap(env_path);
  // Fejer's rule is exact to 2L + 1 texels a side (sh_projection.h): above that the bands alias.
  const int spectrum_lmax = std::min(requested_lmax, (std::min(envmap.width, envmap.height) - 1) / 2);
  if (spectrum_lmax <= static_cast<int>(*std::max_element(degrees.begin(), degrees.end())))
    throw Error(ExitCode::kUsage, env_path + ": " + std::to_string(envmap.width) + "x" + std::to_string(envmap.height) +
                                      " holds bands up to " + std::to_string(spectrum_lmax) + ", not above every --degrees");
  const std::vector<double> energy = sh::luminanceBandEnergy(sh::projectEquirect(envmap, spectrum_lmax));
  if (!(energy[0] > 0.0)) throw Error(ExitCode::kBadEnvmap, env_path + ": the envmap is black: it has no energy to share");
  nlohmann::json shares = nlohmann::json::array();
  for (double width : widths) {
    const std::vector<double> g = sh::isotropicGaussianAttenuation(width, spectrum_lmax);
    // Bands above the spectrum are not counted: say so where the footprint still lets them through.
    if (g[spectrum_lmax] * g[spectrum_lmax] > 1e-4)
      std::fprintf(stderr, "isd sh residual-share: warning: the spectrum stops at l = %d, and at sigma %g that band "
                   "still passes %.1e of its energy: the bands above it are not counted\n", spectrum_lmax, width,
                   g[spectrum_lmax] * g[spectrum_lmax]);
    for (double degree : degrees)
      shares.push_back({{"sigma", width}, {"lmax", static_cast<int>(degree)},
                        {"share", sh::residualShare(energy, static_cast<int>(degree), window, g)}});
  }
  const nlohmann::json out = {{"envmap", env_path}, {"window", sh::windowName(window)},
                              {"spectrum_lmax", spectrum_lmax}, {"shares", shares}};
  std::printf("%s\n", out.dump(1).c_str());
  return 0;
}

}  // namespace

int runSh(const Words& words) {
  if (words.empty() || words[0] == "--help" || words[0] == "-h") {
    std::fputs(kShUsage, words.empty() ? stderr : stdout);
    return words.empty() ? static_cast<int>(ExitCode::kUsage) : 0;
  }
  const Words rest(words.begin() + 1, words.end());
  if (words[0] == "project") return runProject(rest);
  if (words[0] == "reconstruct") return runReconstruct(rest);
  if (words[0] == "directions") return runDirections(rest);
  if (words[0] == "residual-share") return runResidualShare(rest);
  throw Error(ExitCode::kUsage, "unknown sh subcommand '" + words[0] + "'\n" + kShUsage);
}

}  // namespace isd::app
