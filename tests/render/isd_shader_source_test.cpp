// The generated ISD shader's two facts the pass relies on besides its output (which the GPU tests
// check): its operation count (issue 5 rates the pass by it), checked against counts made by hand
// from the recurrence's structure, not from the generator; and the table check that lets it read
// one set of weights per mirror pair.
#include <gtest/gtest.h>

#include <cmath>

#include "render/isd_pass.h"
#include "render/isd_shader_source.h"
#include "render/isd_table.h"

namespace {

// Per lobe at degree L, by hand: the rotation (15), ceil((L+1)/4) table groups (28 each), the
// powers (x + i y)^m (6 per m), then the columns. Column 0: band 0 one FMA (2), band 1 a
// two-multiply step and an FMA (4), each further band a multiply-and-FMA step and an FMA (5).
// Column m > 0: band m the weight times q and two FMAs (5), band m + 1 a two-multiply step more
// (7), each further band a three-flop step more (8).
int64_t handCountPerLobe(int lmax) {
  int64_t flops = 15 + 28 * (lmax / 4 + 1) + 6 * lmax;
  flops += 2 + (lmax >= 1 ? 4 : 0) + 5 * std::max(lmax - 1, 0);
  for (int m = 1; m <= lmax; ++m) {
    const int bands = lmax - m + 1;
    flops += bands == 1 ? 5 : 12 + 8 * (bands - 2);
  }
  return flops;
}

// A mirror pair by hand: two rotations, one set of table groups, two lobes' powers; column 0:
// band 0 the two q added and one FMA (3), band 1 two two-multiply steps more (7), further bands
// two three-flop steps more (9); column m > 0: band m, for C and for S, a multiply, an FMA and an
// FMA onto K (10), band m + 1 two two-multiply steps more (14), further bands two three-flop
// steps more (16).
int64_t handCountPerPair(int lmax) {
  int64_t flops = 30 + 28 * (lmax / 4 + 1) + 12 * lmax;
  flops += 3 + (lmax >= 1 ? 7 : 0) + 9 * std::max(lmax - 1, 0);
  for (int m = 1; m <= lmax; ++m) {
    const int bands = lmax - m + 1;
    flops += bands == 1 ? 10 : 24 + 16 * (bands - 2);
  }
  return flops;
}

TEST(GeneratedShaderWork, MatchesTheHandCount) {
  for (int lmax : {1, 2, 7, 15, 30}) {
    const isd::render::GeneratedShaderWork work = isd::render::generatedShaderWork(lmax);
    EXPECT_EQ(work.flops_per_lobe, handCountPerLobe(lmax)) << "L = " << lmax;
    EXPECT_EQ(work.flops_per_pair, handCountPerPair(lmax)) << "L = " << lmax;
    // The first lobe assigns K: a multiply instead of an FMA for each of its (L+1)^2 terms.
    EXPECT_EQ(work.flops_first_lobe, handCountPerLobe(lmax) - (lmax + 1) * (lmax + 1)) << "L = " << lmax;
    EXPECT_EQ(work.flops_two_lobes, 2 * handCountPerLobe(lmax)) << "L = " << lmax;
    EXPECT_EQ(work.flops_per_pixel, 6 * (lmax + 1) * (lmax + 1)) << "L = " << lmax;  // one RGB FMA per coefficient
  }
  // Worked out in full for the benchmark's degree: 15 + 112 + 90 + 76 + 901, and for a pair
  // 30 + 112 + 180 + 136 + 1802; a table pixel adds 6 x 256 for its dot product.
  const isd::render::GeneratedShaderWork work = isd::render::generatedShaderWork(15);
  EXPECT_EQ(work.flops_per_lobe, 1194);
  EXPECT_EQ(work.flops_per_pair, 2260);
  EXPECT_EQ(work.flopsPerPixel(15, true), (1194 - 256) + 7 * 2260 + 1536);
  EXPECT_EQ(work.flopsPerPixel(31, false), (1194 - 256) + 30 * 1194 + 1536);
  EXPECT_EQ(work.flopsPerPixel(4, false), (1194 - 256) + 3 * 1194 + 1536);  // an even count ends on one lobe
}

TEST(GeneratedShaderWork, IsAboutHalfOfThePaperOrder) {
  // Issue 5's model of the paper's order: 9.3 flops per basis function per lobe. The swapped order
  // leaves the RGB multiply-adds out of the lobes: 4.7 per basis function at L = 15.
  const double per_basis = double(isd::render::generatedShaderWork(15).flops_per_lobe) / 256.0;
  EXPECT_GT(per_basis, 4.0);
  EXPECT_LT(per_basis, 5.0);
}

// The real tables: the mirror-pair decomposition has the structure, the general one does not; a
// mirror pair whose weights differ anywhere, or whose directions are not mirrored, is refused.
TEST(HasMirrorPairs, HoldsExactlyForTheMirrorPairTables) {
  const isd::sh::ShCoefficientsRGB env(4, isd::sh::Window::kNone);
  using isd::sh::DirectionUsage;
  const auto pairs = isd::render::makeIsdSetup(4, env, isd::render::IsdVariant::kGenerated, DirectionUsage::kMirrorPairs, nullptr);
  const auto general = isd::render::makeIsdSetup(4, env, isd::render::IsdVariant::kGenerated, DirectionUsage::kMinimumNorm, nullptr);
  EXPECT_TRUE(isd::render::hasMirrorPairs(pairs.table));
  EXPECT_FALSE(isd::render::hasMirrorPairs(general.table));

  isd::render::IsdTableData broken = pairs.table;
  const size_t directions = broken.directions.size();
  ASSERT_EQ(directions, 5u);
  broken.weights[7 * directions + 3] = std::nextafter(broken.weights[7 * directions + 3], 1.0f);  // lobe 3 of pair (3, 4)
  EXPECT_FALSE(isd::render::hasMirrorPairs(broken));
  broken = pairs.table;
  broken.directions[2].y = -broken.directions[2].y + 0.5f;
  EXPECT_FALSE(isd::render::hasMirrorPairs(broken));
}

// A table with the mirror-pair structure (centre lobe, then pairs {d, (-d.x, -d.y, d.z)} with equal
// weights), of any degree and direction count, without solving for its weights.
isd::render::IsdTableData mirrorPairShape(int lmax, int directions) {
  isd::render::IsdTableData table;
  table.lmax = lmax;
  table.sigma_count = table.aspect_count = 2;
  table.directions.push_back(glm::vec4(0, 0, 1, 0));
  for (int pair = 0; 2 * pair + 1 < directions; ++pair) {
    const float angle = 0.3f * float(pair + 1), tilt = 0.2f + 0.05f * float(pair);
    const glm::vec4 d(std::sin(tilt) * std::cos(angle), std::sin(tilt) * std::sin(angle), std::cos(tilt), 0);
    table.directions.push_back(d);
    table.directions.push_back(glm::vec4(-d.x, -d.y, d.z, 0));
  }
  table.weights.assign(size_t(table.sigma_count) * table.aspect_count * (lmax + 1) * directions, 0.25f);
  return table;
}

// The generated shader unrolls its pair loop while the lobes' basis functions stay within the
// bound, and never for the generic variant or a table without mirror pairs.
TEST(UnrolledDirections, FollowsTheBoundAndTheVariant) {
  using isd::render::IsdVariant;
  using isd::render::unrolledDirections;
  const auto l15 = mirrorPairShape(15, 15), l22 = mirrorPairShape(22, 23), l30 = mirrorPairShape(30, 31);
  ASSERT_TRUE(isd::render::hasMirrorPairs(l15));
  ASSERT_TRUE(isd::render::hasMirrorPairs(l30));
  EXPECT_EQ(unrolledDirections(l15, IsdVariant::kGenerated), 15);
  EXPECT_EQ(unrolledDirections(l22, IsdVariant::kGenerated), 23);  // 23 x 529 basis functions, within the bound
  EXPECT_EQ(unrolledDirections(l30, IsdVariant::kGenerated), 0);   // 31 x 961: beyond it
  EXPECT_EQ(unrolledDirections(l15, IsdVariant::kGeneric), 0);
  auto unpaired = l15;
  unpaired.weights[3] = 0.5f;  // lobe 3 no longer weighs what its pair partner 4 does
  ASSERT_FALSE(isd::render::hasMirrorPairs(unpaired));
  EXPECT_EQ(unrolledDirections(unpaired, IsdVariant::kGenerated), 0);
}

}  // namespace
