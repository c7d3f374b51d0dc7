// The generated ISD source's operation count (issue 5 rates the pass by it), checked against
// counts made by hand from the recurrence's structure, not from the generator.
#include <gtest/gtest.h>

#include "render/isd_shader_source.h"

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

TEST(GeneratedShaderWork, MatchesTheHandCount) {
  for (int lmax : {1, 2, 7, 15, 30}) {
    const isd::render::GeneratedShaderWork work = isd::render::generatedShaderWork(lmax);
    EXPECT_EQ(work.flops_per_lobe, handCountPerLobe(lmax)) << "L = " << lmax;
    EXPECT_EQ(work.flops_per_pixel, 6 * (lmax + 1) * (lmax + 1)) << "L = " << lmax;  // one RGB FMA per coefficient
  }
  // Worked out in full for the benchmark's degree: 15 + 112 + 90 + 76 + 901.
  EXPECT_EQ(isd::render::generatedShaderWork(15).flops_per_lobe, 1194);
}

TEST(GeneratedShaderWork, IsAboutHalfOfThePaperOrder) {
  // Issue 5's model of the paper's order: 9.3 flops per basis function per lobe. The swapped order
  // leaves the RGB multiply-adds out of the lobes: 4.7 per basis function at L = 15.
  const double per_basis = double(isd::render::generatedShaderWork(15).flops_per_lobe) / 256.0;
  EXPECT_GT(per_basis, 4.0);
  EXPECT_LT(per_basis, 5.0);
}

}  // namespace
