// `isd stress` section: cond(M_l) of the shipped sets against random and Fibonacci sets, and of
// the default mirror-pair sets (sh/mirror_pairs.h) on the kernel's symmetric subspace.
#include <algorithm>

#include "sh/directions.h"
#include "sh/mirror_pairs.h"
#include "sh_cli/stress_report.h"

namespace isd::sh_cli {
namespace {

double worst(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

}  // namespace

void stressConditioning(StressReport& report, const StressOptions& options) {
  using sh::DirectionUsage;
  report.heading("Conditioning of the shared direction sets");
  const int curve_lmax = options.quick ? 30 : 80;
  const std::vector<sh::Vec3> optimised = sh::shippedDirections(curve_lmax);
  const std::vector<sh::Vec3> random = sh::randomDirections(2 * curve_lmax + 1, 7);
  const std::vector<sh::Vec3> fibonacci = sh::fibonacciDirections(2 * curve_lmax + 1);
  const auto opt_min = sh::bandConditionNumbers(optimised, curve_lmax, DirectionUsage::kMinimumNorm);
  const auto opt_square = sh::bandConditionNumbers(optimised, curve_lmax, DirectionUsage::kSquarePrefix);
  const auto random_min = sh::bandConditionNumbers(random, curve_lmax, DirectionUsage::kMinimumNorm);
  const auto fibonacci_min = sh::bandConditionNumbers(fibonacci, curve_lmax, DirectionUsage::kMinimumNorm);
  std::vector<std::vector<double>> series;
  for (int l = 0; l <= curve_lmax; ++l)
    series.push_back({double(l), opt_min[l], opt_square[l], random_min[l], fibonacci_min[l]});
  report.csv("cond_curve", {"l", "optimised_min_norm", "optimised_square_prefix", "random_min_norm", "fibonacci_min_norm"}, series);
  report.paragraph("cond(M_l) against l for one set of 2L+1 = " + std::to_string(2 * curve_lmax + 1) +
                   " directions (L = " + std::to_string(curve_lmax) +
                   "): the shipped optimised set (minimum-norm and square-prefix usage), a uniformly random "
                   "set (seed 7) and the spherical Fibonacci set, both minimum-norm. Values above ~1e8 mean "
                   "numerically singular (cond is computed from the eigenvalues of M M^T).");
  report.image("stability_cond.png", "cond(M_l) against l");

  std::vector<std::vector<std::string>> rows;
  std::string summary = "Worst cond(M_l) of the shipped sets, minimum norm:";
  std::string pairs_summary = "Worst cond of the default mirror-pair sets (half the directions):";
  double worst_square = 0.0;
  for (int lmax : {5, 10, 15, 20, 30, 40, 80}) {
    if (options.quick && lmax > 30) break;
    const auto set = sh::shippedDirections(lmax);
    const auto mn = sh::bandConditionNumbers(set, lmax, DirectionUsage::kMinimumNorm);
    const auto sq = sh::bandConditionNumbers(set, lmax, DirectionUsage::kSquarePrefix);
    const int worst_band = static_cast<int>(std::max_element(mn.begin(), mn.end()) - mn.begin());
    const auto rnd = sh::bandConditionNumbers(sh::randomDirections(2 * lmax + 1, 7), lmax, DirectionUsage::kMinimumNorm);
    const auto fib = sh::bandConditionNumbers(sh::fibonacciDirections(2 * lmax + 1), lmax, DirectionUsage::kMinimumNorm);
    const auto fib_sq = sh::bandConditionNumbers(sh::fibonacciDirections(2 * lmax + 1), lmax, DirectionUsage::kSquarePrefix);
    const auto pairs = sh::mirrorPairConditionNumbers(sh::mirrorPairDirections(lmax), lmax);
    summary += " L = " + std::to_string(lmax) + ": **" + formatNumber(worst(mn)) + "**;";
    pairs_summary += " L = " + std::to_string(lmax) + ": **" + formatNumber(worst(pairs)) + "** (" +
                     std::to_string(sh::mirrorPairDirectionCount(lmax)) + " directions);";
    worst_square = std::max(worst_square, worst(sq));
    rows.push_back({std::to_string(lmax), formatNumber(worst(mn)), std::to_string(worst_band), formatNumber(worst(sq)),
                    formatNumber(worst(rnd)), formatNumber(worst(fib)), formatNumber(worst(fib_sq)),
                    formatNumber(sh::minimumAntipodalSeparation(set) * 180.0 / 3.141592653589793),
                    formatNumber(worst(pairs))});
  }
  report.paragraph("Worst cond(M_l) over l <= L. Targets (issue 3, minimum-norm): <= 35 at L = 15, <= 80 at "
                   "L = 30, <= 160 at L = 80, for the general sets of 2L+1 (minimum-norm usage, "
                   "DirectionUsage::kMinimumNorm). The last column is the default decomposition "
                   "(DirectionUsage::kMirrorPairs, docs/math.md section 3.1): 2 floor(L/2) + 1 mirror-symmetric "
                   "directions spanning only the kernel's even cosine terms, cond of its orbit matrices.");
  report.finding(summary + " targets 35 / 80 / 160 at L = 15 / 30 / 80. Square-prefix use of the same sets reaches " +
                 formatNumber(worst_square) + ", so the minimum-norm usage is the general one (chosen by measurement).");
  report.finding(pairs_summary);
  report.table({"L", "shipped min-norm", "worst band", "shipped square-prefix", "random min-norm",
                "Fibonacci min-norm", "Fibonacci square", "min antipodal sep. (deg)", "mirror pairs"},
               rows);
}

}  // namespace isd::sh_cli
