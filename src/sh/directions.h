// The shared lobe directions of the rotated-zonal decomposition (docs/background.md section 2,
// docs/math.md "Direction set") and the conditioning of the matrices they give.
//
// For each degree L the project ships one set of 2L+1 unit directions (canonical kernel frame,
// +z = kernel centre), shared by all bands l <= L. It is built offline in double, deterministic
// from a seed:
//  1. nested growth: band l appends the two directions that maximise the volume spanned by the
//     band-l lobes (greedy column-pivoted QR, i.e. approximate Fekete points) over a seeded
//     random candidate pool, after rejecting candidates within a cap of an existing direction
//     or of its antipode (a lobe and its antipode are the same function up to sign);
//  2. polish: hill climbing on max_l cond(M_l) in the minimum-norm usage.
// Fibonacci or other symmetric sets are never used (singular, background.md section 2).
//
// Shipped as data in src/sh/direction_data.inc for L = 0..40 and L = 80 (kShippedDegrees);
// regenerate with `isd sh directions --out src/sh/direction_data.inc`. Other degrees are built at
// run time by buildDirectionSet (deterministic; ~1 s at L = 15, minutes at L = 80).
#pragma once

#include <cstdint>
#include <vector>

#include "sh/linear_algebra.h"
#include "sh/vec3.h"

namespace isd::sh {

// How band l uses the directions (docs/math.md):
//  kSquarePrefix: the first 2l+1 of the 2L+1 shared directions, square M_l, lambda_l = M_l^-1 K_l.
//  kMinimumNorm:  all 2L+1, M_l is (2l+1) x (2L+1), lambda_l = M_l^T (M_l M_l^T)^-1 K_l.
//  kMirrorPairs:  the kernel's own symmetry (sh/mirror_pairs.h): its band-l coefficients lie in
//                 the floor(l/2)+1 even-order cosine terms, which mirror-symmetric pairs of lobes
//                 span, so 2 floor(L/2) + 1 directions (L+1 or L) serve every band, minimum norm
//                 within that subspace. The project default: half the directions of the others
//                 per pixel, and better conditioned.
enum class DirectionUsage { kSquarePrefix, kMinimumNorm, kMirrorPairs };
constexpr DirectionUsage kDefaultUsage = DirectionUsage::kMirrorPairs;
const char* usageName(DirectionUsage usage);

constexpr uint64_t kShippedDirectionSeed = 20151102;  // seed of every shipped set
constexpr int kShippedPolishIterations = 1500;       // polish steps of every shipped set
constexpr int kShippedContiguousDegree = 40;         // shipped: L = 0..40 ...
constexpr int kShippedHighDegree = 80;               // ... and L = 80
inline bool isShippedDegree(int lmax) {
  return (lmax >= 0 && lmax <= kShippedContiguousDegree) || lmax == kShippedHighDegree;
}
std::vector<int> shippedDegrees();

// The shipped set for degree L (2L+1 directions). Throws isd::Error(kUsage) for other L.
std::vector<Vec3> shippedDirections(int lmax);
// The shipped set if there is one, else buildDirectionSet(lmax, kShippedDirectionSeed,
// kShippedPolishIterations) (slow for large L; throws kUsage beyond kMaxDirectionDegree).
constexpr int kMaxDirectionDegree = 200;
std::vector<Vec3> directionSet(int lmax);
// The set a usage decomposes on: mirrorPairDirections(lmax) (sh/mirror_pairs.h) for kMirrorPairs,
// else directionSet(lmax).
std::vector<Vec3> directionsFor(int lmax, DirectionUsage usage);
// Its size: 2 floor(L/2) + 1 for kMirrorPairs, else 2L+1.
int directionCount(int lmax, DirectionUsage usage);

struct DirectionBuildOptions {
  int candidates_per_band = 300;  // random candidates drawn per band (more is not better: the
                                  // greedy volume pick is myopic; polish does the rest)
  // Exclusion cap (radians) around existing directions and their antipodes at band l:
  // cap_factor * sqrt(4 pi/(2l+1)), a fraction of the mean spacing of 2l+1 points.
  double cap_factor = 0.25;
};

// Builds the nested list of 2L+1 directions; deterministic in (lmax, seed, options).
std::vector<Vec3> buildNestedDirections(int lmax, uint64_t seed, const DirectionBuildOptions& options = {});

// Hill climbing on max_l cond(M_l) (minimum-norm usage, the top bands): moves one random
// direction by a random tangent step (halved whenever 4(2L+1) moves in a row fail), keeping the
// cap around every other direction and its antipode; accepts only improvements.
std::vector<Vec3> polishDirections(std::vector<Vec3> directions, int lmax, uint64_t seed, int iterations,
                                   double cap_factor = DirectionBuildOptions{}.cap_factor);

// The full construction of a shipped set: nested growth, then polish.
std::vector<Vec3> buildDirectionSet(int lmax, uint64_t seed, int polish_iterations);

// Reference constructions for the stress report: uniformly random directions (seeded), and the
// spherical Fibonacci set z_i = 1 - (2i+1)/N, phi_i = i * golden angle (known to be singular).
std::vector<Vec3> randomDirections(int count, uint64_t seed);
std::vector<Vec3> fibonacciDirections(int count);

// (M_l)_{k,m} = pi_l y_l^k(d_m), rows k = -l..l, columns the first `columns` directions.
Matrix zonalMatrix(const std::vector<Vec3>& directions, int l, int columns);

// cond(M_l) for l = 0..lmax under the given usage (directions.size() must be >= 2 lmax + 1).
std::vector<double> bandConditionNumbers(const std::vector<Vec3>& directions, int lmax, DirectionUsage usage);

// Smallest angle (radians) between any direction and the antipode of another: 0 for a set
// with an antipodal pair.
double minimumAntipodalSeparation(const std::vector<Vec3>& directions);

}  // namespace isd::sh
