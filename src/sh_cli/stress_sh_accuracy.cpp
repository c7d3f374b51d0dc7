// `isd stress` section: SH evaluation accuracy against degree, float and double.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "sh/sh_eval.h"
#include "sh/vec3.h"
#include "sh_cli/stress_report.h"

namespace isd::sh_cli {
namespace {

// Probe directions: poles, near-poles, the sin t = 1/e underflow zone, the equator, random.
std::vector<sh::Vec3> probeDirections(int random_count) {
  std::vector<double> zs = {1.0, -1.0, 1.0 - 1e-12, -1.0 + 1e-9, 1.0 - 1e-6, std::sqrt(1.0 - std::exp(-2.0)),
                            -std::sqrt(1.0 - std::exp(-2.0)), 0.0, 0.5};
  uint64_t state = 12345;
  for (int i = 0; i < random_count; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    zs.push_back(2.0 * static_cast<double>(state >> 11) * 0x1.0p-53 - 1.0);
  }
  std::vector<sh::Vec3> directions;
  for (size_t i = 0; i < zs.size(); ++i) {
    const double s = std::sqrt(std::max(0.0, 1.0 - zs[i] * zs[i])), phi = 0.7 + 2.3 * i;
    directions.push_back({s * std::cos(phi), s * std::sin(phi), zs[i]});
  }
  return directions;
}

}  // namespace

void stressShAccuracy(StressReport& report, const StressOptions& options) {
  const int lmax = options.quick ? 300 : 1000;
  report.heading("SH evaluation accuracy against degree");
  // 1. float against double (double is itself checked against mpmath below and in the tests).
  const std::vector<sh::Vec3> probes = probeDirections(options.quick ? 8 : 40);
  const sh::ShEvaluator<float> evaluator_float(lmax);
  const sh::ShEvaluator<double> evaluator_double(lmax);
  std::vector<float> vf(evaluator_float.count());
  std::vector<double> vd(evaluator_double.count());
  std::vector<double> float_error(lmax + 1, 0.0);
  long long non_finite = 0;
  for (const sh::Vec3& d : probes) {
    evaluator_float.evaluate(float(d.x), float(d.y), float(d.z), vf.data());
    evaluator_double.evaluate(d.x, d.y, d.z, vd.data());
    for (int l = 0; l <= lmax; ++l)
      for (int k = -l; k <= l; ++k) {
        const int i = sh::shIndex(l, k);
        if (!std::isfinite(vf[i]) || !std::isfinite(vd[i])) ++non_finite;
        float_error[l] = std::max(float_error[l], std::abs(double(vf[i]) - vd[i]) / sh::bandMagnitude(l));
      }
  }
  // 2. double against the mpmath vectors (degrees present in the file).
  std::map<int, double> double_error;
  std::ifstream file(options.reference_file);
  const bool have_reference = static_cast<bool>(file);
  if (have_reference) {
    std::string line;
    sh::Vec3 at{2, 2, 2};
    const sh::ShEvaluator<double> reference_evaluator(1000);
    std::vector<double> values(reference_evaluator.count());
    while (std::getline(file, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      int l, k;
      double x, y, z;
      std::string text;
      fields >> l >> k >> x >> y >> z >> text;
      if (l > 1000) continue;
      if (x != at.x || y != at.y || z != at.z) {
        reference_evaluator.evaluate(x, y, z, values.data());
        at = {x, y, z};
      }
      double& worst = double_error[l];
      worst = std::max(worst, std::abs(values[sh::shIndex(l, k)] - std::strtod(text.c_str(), nullptr)) / sh::bandMagnitude(l));
    }
  }
  int breakdown_1e3 = -1, breakdown_1e1 = -1;
  for (int l = 0; l <= lmax; ++l) {
    if (breakdown_1e3 < 0 && float_error[l] > 1e-3) breakdown_1e3 = l;
    if (breakdown_1e1 < 0 && float_error[l] > 1e-1) breakdown_1e1 = l;
  }
  std::vector<std::vector<double>> series;
  for (int l = 1; l <= lmax; ++l) series.push_back({double(l), float_error[l], double_error.count(l) ? double_error[l] : NAN});
  report.csv("sh_error", {"l", "float_vs_double", "double_vs_mpmath"}, series);
  std::vector<std::vector<std::string>> rows;
  for (int l : {1, 5, 15, 40, 80, 100, 150, 200, 250, 300, 600, 1000}) {
    if (l > lmax) break;
    rows.push_back({std::to_string(l), formatNumber(float_error[l]),
                    double_error.count(l) ? formatNumber(double_error[l]) : "-"});
  }
  report.paragraph("Maximum error over " + std::to_string(probes.size()) +
                   " probe directions (poles, 1e-12 and 1e-6 from them, sin t = 1/e, equator, random) "
                   "and all orders, relative to the band magnitude sqrt((2l+1)/(4 pi)). Float is the float "
                   "recurrence against the double one; double (a long-double recurrence) is against the "
                   "mpmath vectors of tools/sh_reference (" +
                   std::string(have_reference ? "found" : "NOT found: run from the repository root") + ").");
  report.table({"l", "float error", "double error (mpmath)"}, rows);
  report.paragraph("Float breakdown: first degree with error > 1e-3 is l = " +
                   (breakdown_1e3 < 0 ? std::string("none <= ") + std::to_string(lmax) : std::to_string(breakdown_1e3)) +
                   "; first with error > 0.1 is l = " +
                   (breakdown_1e1 < 0 ? std::string("none <= ") + std::to_string(lmax) : std::to_string(breakdown_1e1)) +
                   ". Non-finite values (float and double, all probes, l <= " + std::to_string(lmax) +
                   "): " + std::to_string(non_finite) + ".");
  report.finding("SH evaluation: float error (vs double, relative to the band magnitude) " + formatNumber(float_error[std::min(40, lmax)]) +
                 " at l = 40, " + formatNumber(float_error[std::min(150, lmax)]) + " at l = 150; **float breakdown (error > 1e-3) at l = " +
                 (breakdown_1e3 < 0 ? std::string("none <= ") + std::to_string(lmax) : std::to_string(breakdown_1e3)) +
                 "**; double vs mpmath " + (double_error.count(1000) ? formatNumber(double_error[1000]) : std::string("-")) +
                 " at l = 1000; " + std::to_string(non_finite) + " non-finite values.");
  report.image("stability_sh_error.png", "SH error against degree");
}

}  // namespace isd::sh_cli
