// `isd stress` section: ISD error against brute force (float and double) and the table's own
// interpolation error.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "io/envmap_io.h"
#include "sh/decomposition_table.h"
#include "sh/reference.h"
#include "sh/sh_projection.h"
#include "sh_cli/stress_report.h"

namespace isd::sh_cli {
namespace {

// The environment the integrals run against: the first real envmap projected at L (Hann), or a
// synthetic band-limited one (decaying random spectrum) when none is available.
sh::ShCoefficientsRGB testEnvironment(int lmax, const StressOptions& options, std::string& name) {
  for (const auto& path : options.envmaps) {
    try {
      const ImageRGB env = io::loadEnvmap(path);
      name = path.filename().string() + " (Hann)";
      return sh::applyWindow(sh::projectEquirect(env, lmax, sh::RowQuadrature::kFejer, options.threads), sh::Window::kHann);
    } catch (const std::exception&) {
    }
  }
  name = "synthetic band-limited";
  sh::ShCoefficientsRGB env(lmax, sh::Window::kNone);
  uint64_t state = 99;
  for (int l = 0; l <= lmax; ++l)
    for (int k = -l; k <= l; ++k)
      for (int c = 0; c < 3; ++c) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const double u = 2.0 * static_cast<double>(state >> 11) * 0x1.0p-53 - 1.0;
        env.rgb[sh::shIndex(l, k)][c] = l == 0 ? 4.0 : u / (1.0 + l);
      }
  return env;
}

sh::Rotation sampleRotation(int index) {
  const double a = 0.9 + 1.7 * index, b = 0.4 + 2.3 * index;
  const sh::Vec3 centre = {std::sin(a) * std::cos(b), std::sin(a) * std::sin(b), std::cos(a)};
  return sh::rotationFromCentreAndMajor(centre, {std::cos(3.0 * a), std::sin(2.0 * b), 0.3});
}

// Worst relative-to-mean error over channels.
double relativeError(const std::array<double, 3>& value, const std::array<double, 3>& truth, const sh::ShCoefficientsRGB& env) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double mean = std::abs(env.rgb[0][c]) / std::sqrt(4.0 * std::numbers::pi);
    worst = std::max(worst, std::abs(value[c] - truth[c]) / mean);
  }
  return worst;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

void stressIsdError(StressReport& report, const StressOptions& options) {
  report.heading("ISD error against brute-force quadrature");
  const sh::DecompositionTableParams defaults;
  const std::vector<double> sigmas = {defaults.sigma_min, 0.02, 0.1, 0.4, defaults.sigma_max};
  const std::vector<double> aspects = {1.0, 0.3, defaults.aspect_min};
  std::vector<std::vector<std::string>> rows;
  std::vector<std::vector<double>> series;
  std::string env_name;
  for (int lmax : {5, 15, 30, 40, 80}) {
    if (options.quick && lmax > 15) break;
    const auto start = std::chrono::steady_clock::now();
    const sh::ShCoefficientsRGB env = testEnvironment(lmax, options, env_name);
    const sh::ZonalSolver solver(sh::directionsFor(lmax, sh::kDefaultUsage), lmax, sh::kDefaultUsage);
    const int rotations = lmax >= 40 ? 1 : 2;
    std::vector<double> double_errors, float_errors;
    double worst_double = 0.0, worst_float = 0.0;
    std::string worst_shape;
    for (double sigma : sigmas)
      for (double aspect : aspects) {
        const sh::KernelShape shape{sigma, sigma * aspect};
        const sh::ZonalWeights w = solver.solve(sh::kernelShCoefficients(shape, lmax).values);
        for (int r = 0; r < rotations; ++r) {
          const sh::Rotation rotation = sampleRotation(r + lmax);
          const auto truth = sh::bruteForceIntegral(shape, rotation, env, lmax >= 40 ? 1 : 2);
          const double e_double = relativeError(sh::isdIntegral(w, solver.directions(), env, rotation), truth, env);
          const double e_float = relativeError(sh::isdIntegralFloat(w, solver.directions(), env, rotation), truth, env);
          double_errors.push_back(e_double);
          float_errors.push_back(e_float);
          series.push_back({double(lmax), sigma, aspect, e_double, e_float});
          worst_double = std::max(worst_double, e_double);
          if (e_float > worst_float) {
            worst_float = e_float;
            char shape_text[64];
            std::snprintf(shape_text, sizeof shape_text, "(%.3g, %.3g)", sigma, aspect);
            worst_shape = shape_text;
          }
        }
      }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.finding("ISD vs brute force at L = " + std::to_string(lmax) + ": double " + formatNumber(worst_double) +
                   ", float " + formatNumber(worst_float) + " (worst, relative to the mean radiance).");
    rows.push_back({std::to_string(lmax), env_name, std::to_string(double_errors.size()), formatNumber(worst_double),
                    formatNumber(median(double_errors)), formatNumber(worst_float), formatNumber(median(float_errors)),
                    worst_shape, formatNumber(seconds, 2)});
  }
  report.csv("isd_error", {"L", "sigma_major", "aspect", "double_error", "float_error"}, series);
  report.paragraph("|I_ISD - I_brute| / (mean radiance), worst channel, over sigma_major in {" +
                   formatNumber(sigmas.front()) + ", 0.02, 0.1, 0.4, " + formatNumber(sigmas.back()) +
                   "} rad (the table's range) x aspect in {1, 0.3, 0.05} x 1-2 rotations. Lambda solved directly "
                   "for each kernel (the default mirror-pair decomposition, docs/math.md 3.1); float = float directions, float "
                   "recurrence, float weights and sums, as on the GPU. Brute force: Gauss-Legendre x trapezoid in "
                   "the kernel frame against E_L (refinement 2, 1 for L >= 40).");
  report.table({"L", "environment", "cases", "double max", "double median", "float max", "float median",
                "worst float (sigma, aspect)", "seconds"},
               rows);
  report.image("stability_isd_error.png", "ISD error against sigma");

  // Table interpolation error: at every cell centre, table lookup against the exact decomposition.
  std::vector<std::vector<std::string>> table_rows;
  for (int lmax : {5, 15, 30}) {
    if (options.quick && lmax > 15) break;
    sh::DecompositionTableParams params;
    params.lmax = lmax;
    const auto start = std::chrono::steady_clock::now();
    const sh::DecompositionTable table = sh::buildDecompositionTable(params, options.threads);
    const double build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const sh::ShCoefficientsRGB env = testEnvironment(lmax, options, env_name);
    const sh::ZonalSolver solver(table.directions, lmax, params.usage);
    std::vector<double> errors;
    double worst = -1.0, worst_sigma = 0.0, worst_aspect = 0.0;
    const int stride = options.quick ? 4 : 1;
    for (int i = 0; i + 1 < params.sigma_count; i += stride)
      for (int j = 0; j + 1 < params.aspect_count; j += stride) {
        const double sigma = std::sqrt(table.gridSigma(i) * table.gridSigma(i + 1));
        const double aspect = 0.5 * (table.gridAspect(j) + table.gridAspect(j + 1));
        const sh::ZonalWeights exact = solver.solve(sh::kernelShCoefficients({sigma, sigma * aspect}, lmax).values);
        const sh::Rotation rotation = sampleRotation(i + 3 * j);
        const auto truth = sh::isdIntegral(exact, table.directions, env, rotation);
        const auto looked_up = sh::isdIntegral(table.lookup(sigma, aspect), table.directions, env, rotation);
        double error = 0.0;  // relative to the integral itself (or the mean, if the integral is smaller)
        for (int c = 0; c < 3; ++c)
          error = std::max(error, std::abs(looked_up[c] - truth[c]) /
                                      std::max(std::abs(truth[c]), std::abs(env.rgb[0][c]) / std::sqrt(4.0 * std::numbers::pi)));
        errors.push_back(error);
        if (error > worst) {
          worst = error;
          worst_sigma = sigma;
          worst_aspect = aspect;
        }
      }
    report.finding("Table interpolation error at L = " + std::to_string(lmax) + " (" + std::to_string(params.sigma_count) +
                   " x " + std::to_string(params.aspect_count) + "): median " + formatNumber(median(errors)) + ", worst " +
                   formatNumber(worst) + " of the integral.");
    table_rows.push_back({std::to_string(lmax),
                          std::to_string(params.sigma_count) + " x " + std::to_string(params.aspect_count),
                          formatNumber(worst), formatNumber(worst_sigma) + ", " + formatNumber(worst_aspect),
                          formatNumber(median(errors)),
                          formatNumber(table.worst_convergence), formatNumber(build_seconds, 2),
                          formatNumber(table.weights.size() * 4.0 / 1048576.0, 3)});
  }
  report.paragraph("Table interpolation error: at the centre of every grid cell (geometric mean sigma, mean aspect), "
                   "the ISD integral with bilinearly interpolated weights against the exactly decomposed kernel, "
                   "relative to the exact integral (or the mean radiance where that is larger), one rotation per "
                   "cell. The error is second order in the grid steps; it is largest for wide, elongated kernels "
                   "(sigma ~ 1 rad), whose low bands change fastest with sigma. Default grid: sigma_major log-spaced over [" +
                   formatNumber(defaults.sigma_min) + ", " + formatNumber(defaults.sigma_max) + "] rad, aspect over [" +
                   formatNumber(defaults.aspect_min) + ", 1].");
  table_rows.empty() ? void() : report.table({"L", "grid", "max", "at (sigma, aspect)", "median", "kernel quadrature convergence", "build (s)", "GPU MiB (float)"}, table_rows);
}

}  // namespace isd::sh_cli
