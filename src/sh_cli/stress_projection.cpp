// `isd stress` section: projection timing (2048 x 1024 at L = 15 and 80) and envmaps on disk.
#include <chrono>
#include <cmath>
#include <functional>

#include "io/envmap_io.h"
#include "sh/sh_projection.h"
#include "sh_cli/stress_report.h"

namespace isd::sh_cli {
namespace {

double secondsFor(const std::function<void()>& job, int repeats) {
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    job();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

// A smooth-plus-sharp synthetic map (so timing does not depend on the assets being present).
ImageRGB syntheticMap(int width, int height) {
  ImageRGB image(width, height);
  for (int i = 0; i < height; ++i)
    for (int j = 0; j < width; ++j) {
      float* t = image.at(j, i);
      t[0] = 1.0f + 0.5f * std::sin(0.01f * j) * std::cos(0.02f * i);
      t[1] = (i < height / 2) ? 2.0f : 0.3f;
      t[2] = ((i / 16 + j / 16) % 2) ? 1.0f : 0.0f;
    }
  return image;
}

}  // namespace

void stressProjection(StressReport& report, const StressOptions& options) {
  report.heading("Projection time");
  std::vector<std::vector<std::string>> rows;
  const ImageRGB map = syntheticMap(2048, 1024);
  for (int lmax : {15, 80}) {
    if (options.quick && lmax > 15) break;
    std::vector<int> thread_counts = {1};
    if (options.threads > 1) thread_counts.push_back(options.threads);
    for (int threads : thread_counts) {
      const double seconds = secondsFor([&] { sh::projectEquirect(map, lmax, sh::RowQuadrature::kFejer, threads); },
                                        lmax > 15 ? 1 : 3);
      const sh::ShCoefficientsRGB coefficients = sh::projectEquirect(map, lmax, sh::RowQuadrature::kFejer, threads);
      const double recon = secondsFor([&] { sh::reconstructEquirect(coefficients, 2048, 1024, threads); }, lmax > 15 ? 1 : 3);
      rows.push_back({"synthetic 2048x1024", std::to_string(lmax), std::to_string(threads), formatNumber(seconds),
                      formatNumber(recon)});
      if (threads == 1)
        report.finding("Projection of a 2048x1024 map at L = " + std::to_string(lmax) + ": **" + formatNumber(seconds) +
                       " s** on one thread (reconstruction " + formatNumber(recon) + " s).");
    }
  }
  for (const auto& path : options.envmaps) {
    try {
      const ImageRGB env = io::loadEnvmap(path);
      const double seconds = secondsFor([&] { sh::projectEquirect(env, 15, sh::RowQuadrature::kFejer, options.threads); }, 1);
      rows.push_back({path.filename().string() + " " + std::to_string(env.width) + "x" + std::to_string(env.height), "15",
                      std::to_string(options.threads), formatNumber(seconds), "-"});
    } catch (const std::exception& error) {
      report.paragraph("could not load " + path.string() + ": " + error.what());
    }
  }
  report.paragraph("Wall-clock seconds, best of 3 (L = 15) or 1 (L = 80), Release build, this 2-core machine "
                   "(shared with other jobs, so absolute times vary; compare within the table). Separable "
                   "projection, O(W H L + H L^2); reconstruction to the same size alongside.");
  report.table({"map", "L", "threads", "project (s)", "reconstruct (s)"}, rows);
}

}  // namespace isd::sh_cli
