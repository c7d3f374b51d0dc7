// Mirror-symmetric lobe pairs: the direction set of the project's default decomposition
// (DirectionUsage::kMirrorPairs, docs/math.md "Mirror pairs").
//
// The kernel is even in a and in b in its canonical frame (kernel.h), so band l of its SH
// expansion holds only the even-order cosine terms k = 0, 2, .. <= l: floor(l/2) + 1 of them
// instead of 2l+1. A pair of lobes {d, (-d.x, -d.y, d.z)} with d in the plane y = 0 or x = 0 is
// mapped onto itself by both mirrors, so the mean of its two zonal harmonics lies in that
// subspace as well, and the lobe at the kernel's centre with floor(L/2) such pairs spans it for
// every band l <= L. Per band, K_l = Mbar_l mu_l with (Mbar_l)_{i,j} = pi_l y_l^{2i}(d_j) over
// the orbits j (the centre, then one direction of each pair), solved with minimum norm; each lobe
// of a pair gets half its pair's weight, and the ISD sum (decomposition.h) runs over
// 2 floor(L/2) + 1 directions instead of 2L+1.
//
// Such a set is exactly singular for the general decomposition (background.md section 2: a
// C2-symmetric set cannot span a whole band); it only has to span the kernel's subspace, and
// does, better conditioned than the general sets (tests/sh/mirror_pairs_test.cpp).
//
// Layout: directions[0] = +z; directions[2j-1] = d_j and directions[2j] = (-d_j.x, -d_j.y, d_j.z)
// for j = 1..floor(L/2), each d_j in the upper hemisphere (a pair and its antipodal pair would
// give the same function up to sign).
#pragma once

#include <cstdint>
#include <vector>

#include "sh/linear_algebra.h"
#include "sh/vec3.h"

namespace isd::sh {

int mirrorPairOrbitCount(int lmax);      // floor(L/2) + 1: the centre and the pairs
int mirrorPairDirectionCount(int lmax);  // 2 floor(L/2) + 1

// The set for degree L: buildMirrorPairDirections with the shipped seed, built once per process
// (milliseconds at L = 15, about a second at L = 40). Throws isd::Error(kUsage) outside
// [0, kMaxDirectionDegree].
std::vector<Vec3> mirrorPairDirections(int lmax);

// Deterministic in (lmax, seed, iterations): seeded starts, then hill climbing on the worst
// cond(Mbar_l) over l <= L (one pair's angle moved, or moved to the other plane, per step).
std::vector<Vec3> buildMirrorPairDirections(int lmax, uint64_t seed, int iterations);

// True when `directions` has the layout above for degree L (to 1e-12).
bool isMirrorPairSet(const std::vector<Vec3>& directions, int lmax);

// (Mbar_l)_{i,j} = pi_l y_l^{2i}(orbit j's first direction): rows k = 0, 2, .. <= l (the cosine
// terms), columns the floor(L/2) + 1 orbits of a mirror-pair set.
Matrix symmetricZonalMatrix(const std::vector<Vec3>& directions, int l);

// cond(Mbar_l) for l = 0..lmax (the minimum-norm solve's conditioning).
std::vector<double> mirrorPairConditionNumbers(const std::vector<Vec3>& directions, int lmax);

}  // namespace isd::sh
