// `isd stress` section: Gibbs undershoot of a sharp envmap with and without windows.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "io/envmap_io.h"
#include "sh/frame.h"
#include "sh/sh_projection.h"
#include "sh_cli/stress_report.h"

namespace isd::sh_cli {
namespace {

// Black sky with a 2.5 degree sun: the sharpest thing an envmap holds.
ImageRGB sunMap(int width, int height) {
  ImageRGB image(width, height);
  const sh::Vec3 sun = sh::normalize({0.3, 0.5, 0.8});
  const double cos_radius = std::cos(2.5 * std::numbers::pi / 180.0);
  for (int i = 0; i < height; ++i)
    for (int j = 0; j < width; ++j) {
      const sh::Vec3 s = sh::shDirectionFromEquirect((j + 0.5) / width, (i + 0.5) / height);
      const float value = sh::dot(s, sun) > cos_radius ? 1.0f : 0.0f;
      for (int c = 0; c < 3; ++c) image.at(j, i)[c] = value;
    }
  return image;
}

double undershootPercent(const ImageRGB& image) {
  float lowest = 1e30f, highest = -1e30f;
  for (size_t i = 1; i < image.texels.size(); i += 3) {  // green channel
    lowest = std::min(lowest, image.texels[i]);
    highest = std::max(highest, image.texels[i]);
  }
  return 100.0 * lowest / highest;
}

}  // namespace

void stressGibbs(StressReport& report, const StressOptions& options) {
  report.heading("Gibbs ringing and windows");
  std::vector<std::pair<std::string, ImageRGB>> maps = {{"2.5 deg sun on black", sunMap(1024, 512)}};
  for (const auto& path : options.envmaps) {
    if (options.quick) break;
    try {
      maps.push_back({path.filename().string(), io::loadEnvmap(path)});
    } catch (const std::exception&) {
    }
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, map] : maps)
    for (int lmax : {15, 30}) {
      const sh::ShCoefficientsRGB raw = sh::projectEquirect(map, lmax, sh::RowQuadrature::kFejer, options.threads);
      std::vector<std::string> row = {name, std::to_string(lmax)};
      for (sh::Window window : {sh::Window::kNone, sh::Window::kHann, sh::Window::kLanczos})
        row.push_back(formatNumber(undershootPercent(sh::reconstructEquirect(sh::applyWindow(raw, window), 512, 256,
                                                                             options.threads)), 3) + " %");
      rows.push_back(row);
    }
  if (!rows.empty())
    report.finding("Gibbs undershoot of a 2.5 degree sun at L = 15: " + rows[0][2] + " unwindowed, " + rows[0][3] +
                   " Hann (the default), " + rows[0][4] + " Lanczos.");
  report.paragraph("min E_L / max E_L (green channel, reconstructed at 512x256) in percent: how far below zero "
                   "the band-limited map rings. The project default window is Hann (sh::kDefaultWindow).");
  report.table({"map", "L", "no window", "Hann", "Lanczos"}, rows);
}

}  // namespace isd::sh_cli
