#include "sh/mirror_pairs.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <string>

#include "core/error.h"
#include "sh/directions.h"
#include "sh/sh_basis.h"
#include "sh/sh_eval.h"
#include "sh/splitmix64.h"

namespace isd::sh {
namespace {

// One pair's first direction: polar angle `angle` from +z, in the plane y = 0 or x = 0.
struct Orbit {
  double angle = 0.0;
  bool in_x_plane = false;  // x = 0 (else y = 0)
};

Vec3 firstDirection(const Orbit& o) {
  const double s = std::sin(o.angle), c = std::cos(o.angle);
  return o.in_x_plane ? Vec3{0.0, s, c} : Vec3{s, 0.0, c};
}

std::vector<Vec3> layout(const std::vector<Orbit>& pairs) {
  std::vector<Vec3> directions{{0.0, 0.0, 1.0}};
  for (const Orbit& o : pairs) {
    const Vec3 d = firstDirection(o);
    directions.push_back(d);
    directions.push_back({-d.x, -d.y, d.z});
  }
  return directions;
}

// y_l^k at `d` for every l <= the evaluator's degree: per orbit, kept while the builder moves one
// orbit at a time.
std::vector<double> valuesAt(const Vec3& d, const ShEvaluator<double>& evaluator) {
  std::vector<double> y(evaluator.count());
  evaluator.evaluate(d.x, d.y, d.z, y.data());
  return y;
}

// The values at each orbit's first direction of a mirror-pair set: the centre, then each pair's.
std::vector<std::vector<double>> orbitValuesOf(const std::vector<Vec3>& directions, int lmax) {
  const ShEvaluator<double> evaluator(lmax);
  std::vector<std::vector<double>> values;
  for (size_t j = 0; j < directions.size(); j += j == 0 ? 1 : 2) values.push_back(valuesAt(directions[j], evaluator));
  return values;
}

// (Mbar_l) from the orbits' values: rows k = 0, 2, .. <= l, columns the orbits.
Matrix symmetricMatrix(const std::vector<std::vector<double>>& values, int l) {
  Matrix m(l / 2 + 1, static_cast<int>(values.size()));
  const double pi_l = zonalFactor(l);
  for (size_t j = 0; j < values.size(); ++j)
    for (int i = 0; 2 * i <= l; ++i) m(i, static_cast<int>(j)) = pi_l * values[j][shIndex(l, 2 * i)];
  return m;
}

double worstCondition(const std::vector<std::vector<double>>& values, int lmax) {
  double worst = 0.0;
  for (int l = 0; l <= lmax; ++l) worst = std::max(worst, conditionNumber(symmetricMatrix(values, l)));
  return std::isfinite(worst) ? worst : 1e300;
}

// An angle strictly inside (0, pi/2): at pi/2 a pair is antipodal, and its mean lobe vanishes in
// every odd band.
constexpr double kMinAngle = 0.02, kMaxAngle = 0.5 * std::numbers::pi - 0.02;

}  // namespace

int mirrorPairOrbitCount(int lmax) { return lmax / 2 + 1; }
int mirrorPairDirectionCount(int lmax) { return 2 * (lmax / 2) + 1; }

Matrix symmetricZonalMatrix(const std::vector<Vec3>& directions, int l) {
  return symmetricMatrix(orbitValuesOf(directions, l), l);
}

std::vector<double> mirrorPairConditionNumbers(const std::vector<Vec3>& directions, int lmax) {
  if (!isMirrorPairSet(directions, lmax))
    throw isd::Error(isd::ExitCode::kInternal, "not a mirror-pair direction set of degree " + std::to_string(lmax));
  std::vector<double> conditions(lmax + 1);
  const std::vector<std::vector<double>> values = orbitValuesOf(directions, lmax);
  for (int l = 0; l <= lmax; ++l) conditions[l] = conditionNumber(symmetricMatrix(values, l));
  return conditions;
}

bool isMirrorPairSet(const std::vector<Vec3>& directions, int lmax) {
  if (lmax < 0 || static_cast<int>(directions.size()) != mirrorPairDirectionCount(lmax)) return false;
  constexpr double kTolerance = 1e-12;
  const Vec3& centre = directions[0];
  if (std::abs(centre.x) > kTolerance || std::abs(centre.y) > kTolerance || std::abs(centre.z - 1.0) > kTolerance)
    return false;
  for (size_t j = 1; j + 1 < directions.size(); j += 2) {
    const Vec3 &d = directions[j], &mirror = directions[j + 1];
    const bool in_plane = std::abs(d.x) <= kTolerance || std::abs(d.y) <= kTolerance;
    const bool mirrored = std::abs(mirror.x + d.x) <= kTolerance && std::abs(mirror.y + d.y) <= kTolerance &&
                          std::abs(mirror.z - d.z) <= kTolerance;
    if (!in_plane || !mirrored || d.z <= 0.0 || std::abs(length(d) - 1.0) > kTolerance) return false;
  }
  return true;
}

std::vector<Vec3> buildMirrorPairDirections(int lmax, uint64_t seed, int iterations) {
  if (lmax < 0 || lmax > kMaxDirectionDegree)
    throw isd::Error(isd::ExitCode::kUsage, "mirror-pair direction set degree " + std::to_string(lmax) +
                                                " outside [0, " + std::to_string(kMaxDirectionDegree) + "]");
  const int pair_count = lmax / 2;
  const ShEvaluator<double> evaluator(lmax);
  SplitMix64 rng{seed ^ 0x6d6972726f72ull};
  // values[0] is the centre's; values[j] that of pair j (pairs[j - 1]).
  auto values_of = [&](const std::vector<Orbit>& pairs) {
    std::vector<std::vector<double>> values{valuesAt({0.0, 0.0, 1.0}, evaluator)};
    for (const Orbit& o : pairs) values.push_back(valuesAt(firstDirection(o), evaluator));
    return values;
  };
  auto random_pairs = [&] {
    std::vector<Orbit> pairs(pair_count);
    for (Orbit& o : pairs) o = {kMinAngle + (kMaxAngle - kMinAngle) * rng.uniform(), rng.uniform() < 0.5};
    return pairs;
  };
  // Seeded starts: the conditioning of a random start is heavy-tailed (background.md section 2).
  constexpr int kStarts = 16;
  std::vector<Orbit> best = random_pairs();
  std::vector<std::vector<double>> values = values_of(best);
  double current = worstCondition(values, lmax);
  for (int s = 1; s < kStarts && pair_count > 0; ++s) {
    std::vector<Orbit> trial = random_pairs();
    std::vector<std::vector<double>> trial_values = values_of(trial);
    const double c = worstCondition(trial_values, lmax);
    if (c < current) best = std::move(trial), values = std::move(trial_values), current = c;
  }
  double step = 0.2;
  int failures = 0;
  for (int iteration = 0; iteration < iterations && pair_count > 0 && step > 1e-6; ++iteration) {
    const int moved = static_cast<int>(rng.next() % static_cast<uint64_t>(pair_count));
    const Orbit previous = best[moved];
    Orbit& o = best[moved];
    if (rng.uniform() < 0.1)
      o.in_x_plane = !o.in_x_plane;
    else
      o.angle = std::clamp(o.angle + step * (2.0 * rng.uniform() - 1.0), kMinAngle, kMaxAngle);
    std::vector<double> previous_values = std::move(values[moved + 1]);
    values[moved + 1] = valuesAt(firstDirection(o), evaluator);
    const double c = worstCondition(values, lmax);
    if (c < current) {
      current = c;
      failures = 0;
    } else {
      best[moved] = previous;
      values[moved + 1] = std::move(previous_values);
      if (++failures >= 8 * pair_count) {  // no improvement at this scale: refine the step
        step *= 0.5;
        failures = 0;
      }
    }
  }
  return layout(best);
}

std::vector<Vec3> mirrorPairDirections(int lmax) {
  static std::mutex mutex;
  static std::map<int, std::vector<Vec3>> built;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = built.find(lmax);
  if (it == built.end())
    it = built.emplace(lmax, buildMirrorPairDirections(lmax, kShippedDirectionSeed, kShippedPolishIterations)).first;
  return it->second;
}

}  // namespace isd::sh
