// `isd stress` section: degenerate inputs, each either handled with a stated limit or rejected
// with a message.
#include <cmath>
#include <functional>
#include <numbers>

#include "core/error.h"
#include "sh/decomposition_table.h"
#include "sh/reference.h"
#include "sh_cli/coeffs_json.h"
#include "sh_cli/stress_report.h"

namespace isd::sh_cli {
namespace {

sh::ShCoefficientsRGB smoothEnvironment(int lmax) {
  sh::ShCoefficientsRGB env(lmax, sh::Window::kNone);
  for (int l = 0; l <= lmax; ++l)
    for (int k = -l; k <= l; ++k)
      for (int c = 0; c < 3; ++c)
        env.rgb[sh::shIndex(l, k)][c] = l == 0 ? 3.0 : std::sin(1.0 + 0.7 * k + 1.3 * l + c) / (1.0 + l);
  return env;
}

double worstRelative(const std::array<double, 3>& a, const std::array<double, 3>& b, const sh::ShCoefficientsRGB& env) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    worst = std::max(worst, std::abs(a[c] - b[c]) / (std::abs(env.rgb[0][c]) / std::sqrt(4.0 * std::numbers::pi)));
  return worst;
}

std::string rejection(const std::function<void()>& attempt) {
  try {
    attempt();
  } catch (const isd::Error& error) {
    return std::string("rejected: ") + error.what();
  }
  return "ACCEPTED (bug)";
}

}  // namespace

void stressDegenerate(StressReport& report, const StressOptions& options) {
  (void)options;
  report.heading("Degenerate inputs");
  constexpr int kL = 15;
  sh::DecompositionTableParams params;
  params.lmax = kL;
  params.sigma_count = 12;
  params.aspect_count = 6;
  const sh::DecompositionTable table = sh::buildDecompositionTable(params, options.threads);
  const sh::ZonalSolver solver(table.directions, kL, params.usage);
  const sh::ShCoefficientsRGB env = smoothEnvironment(kL);
  const sh::Rotation rotation = sh::rotationFromCentreAndMajor({0.2, -0.5, 0.84}, {1.0, 0.3, 0.0});
  const auto at_centre = sh::evaluateExpansion(env, rotation.centre);
  std::vector<std::vector<std::string>> rows;
  for (double sigma : {1e-2, 1e-3, 1e-4, 1e-6, 0.0}) {
    const double table_error = worstRelative(sh::isdIntegral(table.lookup(sigma, 1.0), table.directions, env, rotation), at_centre, env);
    std::string direct = "-";
    if (sigma >= 1e-4)
      direct = formatNumber(worstRelative(
          sh::isdIntegral(solver.solve(sh::kernelShCoefficients({sigma, sigma}, kL).values), table.directions, env, rotation),
          at_centre, env));
    rows.push_back({"sigma -> 0: |I - E_L(r)|, sigma = " + formatNumber(sigma), formatNumber(table_error), direct});
  }
  for (double sigma : {2.0, 3.0, 10.0}) {
    const sh::KernelShape shape{sigma, 0.5 * sigma};
    const auto direct = sh::isdIntegral(solver.solve(sh::kernelShCoefficients(shape, kL).values), table.directions, env, rotation);
    const auto truth = sh::bruteForceIntegral(shape, rotation, env);
    rows.push_back({"past a hemisphere: sigma = " + formatNumber(sigma) + ", aspect 0.5, ISD vs brute force",
                    formatNumber(worstRelative(sh::isdIntegral(table.lookup(sigma, 0.5), table.directions, env, rotation), truth, env)) +
                        " (clamped to sigma_max)",
                    formatNumber(worstRelative(direct, truth, env))});
  }
  for (double aspect : {0.02, 0.005}) {
    const sh::KernelShape shape{0.2, 0.2 * aspect};
    const auto truth = sh::bruteForceIntegral(shape, rotation, env);
    const auto direct = sh::isdIntegral(solver.solve(sh::kernelShCoefficients(shape, kL).values), table.directions, env, rotation);
    rows.push_back({"aspect -> 0: sigma 0.2, aspect " + formatNumber(aspect) + ", ISD vs brute force",
                    formatNumber(worstRelative(sh::isdIntegral(table.lookup(0.2, aspect), table.directions, env, rotation), truth, env)) +
                        " (clamped to aspect_min)",
                    formatNumber(worstRelative(direct, truth, env))});
  }
  report.paragraph("Relative to the mean radiance, L = 15, a smooth synthetic environment; \"table\" uses a 12 x 6 "
                   "table's lookup rules, \"direct\" decomposes the exact kernel.");
  report.table({"case", "table", "direct"}, rows);

  const double nan = std::nan("");
  std::vector<std::vector<std::string>> rejected = {
      {"rotation with det -1", rejection([] { sh::makeRotation({1, 0, 0}, {0, 1, 0}, {0, 0, -1}); })},
      {"non-orthonormal rotation (sheared 1 degree)",
       rejection([] { sh::makeRotation({1, 0, 0}, {0.01745, 0.99985, 0}, {0, 0, 1}); })},
      {"rotation with a NaN", rejection([nan] { sh::makeRotation({nan, 0, 0}, {0, 1, 0}, {0, 0, 1}); })},
      {"kernel width NaN", rejection([&] { table.lookup(nan, 0.5); })},
      {"kernel aspect NaN", rejection([&] { table.lookup(0.1, nan); })},
      {"negative kernel width", rejection([] { sh::validateKernelShape({-0.1, -0.1}); })},
      {"environment coefficient NaN",
       rejection([&] {
         sh::ShCoefficientsRGB bad = env;
         bad.rgb[7][1] = nan;
         sh::validateCoefficients(bad, "environment");
       })},
      {"coefficient JSON with NaN",
       rejection([] { coefficientsFromJson("{\"lmax\": 0, \"window\": \"none\", \"convention\": \"x\", \"coefficients\": [[NaN, 0, 0]]}", "bad.json"); })},
  };
  report.table({"input", "outcome"}, rejected);
}

}  // namespace isd::sh_cli
