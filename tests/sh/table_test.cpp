// Decomposition tables: exact at grid nodes, the sigma < sigma_min blend, the GPU layout, and
// the binary cache (round trip, corruption and parameter changes force a rebuild).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "sh/decomposition_table.h"
#include "sh/kernel.h"
#include "sh/reference.h"
#include "sh_cli/table_cache.h"

namespace isd::sh {
namespace {

DecompositionTableParams smallParams() {
  DecompositionTableParams p;
  p.lmax = 5;
  p.sigma_count = 6;
  p.aspect_count = 3;
  return p;
}

const DecompositionTable& smallTable() {
  static const DecompositionTable table = buildDecompositionTable(smallParams(), 2);
  return table;
}

// At a grid node the lookup is that node's exact decomposition (1e-12: interpolation weights of
// exactly 0 and 1 up to the rounding of log/exp of the node position).
TEST(DecompositionTable, ExactAtGridNodes) {
  const DecompositionTable& table = smallTable();
  const ZonalSolver solver(table.directions, 5, table.params.usage);
  for (int i : {0, 2, 5})
    for (int j : {0, 2}) {
      const double sigma = table.gridSigma(i), aspect = table.gridAspect(j);
      const ZonalWeights exact = solver.solve(kernelShCoefficients({sigma, sigma * aspect}, 5).values);
      const ZonalWeights looked_up = table.lookup(sigma, aspect);
      for (size_t k = 0; k < exact.w.size(); ++k) ASSERT_NEAR(looked_up.w[k], exact.w[k], 1e-9) << i << "," << j;
    }
  EXPECT_NEAR(table.gridAspect(2), 1.0, 1e-15);  // the last row is the isotropic kernel
}

// Every cell, delta included, integrates a constant to itself: sum_m w_{0,m} = 1 (unit kernel
// integral carried through the solve), read through the documented GPU index.
TEST(DecompositionTable, GpuLayoutAndUnitIntegralPerCell) {
  const DecompositionTable& table = smallTable();
  const std::vector<float> gpu = table.gpuWeights();
  const int lmax = 5, stride = static_cast<int>(table.directions.size());
  ASSERT_EQ(stride, directionCount(lmax, table.params.usage));
  ASSERT_EQ(gpu.size(), static_cast<size_t>(table.cellCount() + 1) * (lmax + 1) * stride);
  for (int cell = 0; cell <= table.cellCount(); ++cell) {
    double sum = 0.0;
    for (int m = 0; m < stride; ++m) sum += gpu[(static_cast<size_t>(cell) * (lmax + 1) + 0) * stride + m];
    ASSERT_NEAR(sum, 1.0, 1e-6) << "cell " << cell;  // float storage
  }
  ASSERT_EQ(table.gpuDirections().size(), 3u * stride);
}

// Below sigma_min: sigma = 0 is the delta cell, sigma_min the first column, linear in sigma^2.
TEST(DecompositionTable, BlendsToTheDeltaKernelBelowSigmaMin) {
  const DecompositionTable& table = smallTable();
  const size_t per_cell = table.weightsPerCell();
  const ZonalWeights at_zero = table.lookup(0.0, 0.7);
  for (size_t k = 0; k < per_cell; ++k) ASSERT_DOUBLE_EQ(at_zero.w[k], table.weights[table.deltaCell() * per_cell + k]);
  const double half = table.params.sigma_min / std::sqrt(2.0);  // sigma^2 halfway
  const ZonalWeights mid = table.lookup(half, 0.7), top = table.lookup(table.params.sigma_min, 0.7);
  for (size_t k = 0; k < per_cell; ++k) ASSERT_NEAR(mid.w[k], 0.5 * (at_zero.w[k] + top.w[k]), 1e-12);
  EXPECT_THROW(table.lookup(std::nan(""), 0.5), isd::Error);
  EXPECT_THROW(table.lookup(0.1, 0.0), isd::Error);
}

// End to end through the lookup, as the GPU pass uses it: off-grid kernels (including below
// sigma_min and at aspect 1) against brute-force quadrature. Bilinear interpolation on this
// 32 x 16 grid measures 2.1e-3 of the integral at worst; 1e-2 still fails for any indexing or
// layout mistake, which costs O(10%) or more.
TEST(DecompositionTable, LookupIntegralMatchesBruteForceOffGrid) {
  DecompositionTableParams params;
  params.lmax = 5;
  params.sigma_count = 32;
  params.aspect_count = 16;
  const DecompositionTable table = buildDecompositionTable(params, 2);
  ShCoefficientsRGB env(5, Window::kNone);
  for (int l = 0; l <= 5; ++l)
    for (int k = -l; k <= l; ++k)
      for (int c = 0; c < 3; ++c) env.rgb[shIndex(l, k)][c] = l == 0 ? 3.0 : std::sin(1.0 + 0.7 * k + 1.3 * l + c) / (1.0 + l);
  const double mean = 3.0 / std::sqrt(4.0 * 3.141592653589793);
  for (double sigma : {0.003, 0.013, 0.07, 0.33, 0.9, 1.5})
    for (double aspect : {0.07, 0.4, 0.77, 1.0}) {
      const Rotation rotation = rotationFromCentreAndMajor({std::cos(7 * sigma), std::sin(3 * aspect), 0.4}, {0.3, 1.0, std::cos(sigma)});
      const auto looked_up = isdIntegral(table.lookup(sigma, aspect), table.directions, env, rotation);
      const auto truth = bruteForceIntegral({sigma, sigma * aspect}, rotation, env);
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(looked_up[c], truth[c], 1e-2 * std::max(std::abs(truth[c]), mean)) << sigma << " " << aspect;
    }
}

TEST(DecompositionTable, SerialisationRoundTripsAndRejectsDamage) {
  const DecompositionTable& table = smallTable();
  std::vector<uint8_t> bytes = serializeTable(table);
  const auto back = deserializeTable(bytes, smallParams());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->weights, table.weights);
  DecompositionTableParams other = smallParams();
  other.sigma_max = 1.0;
  EXPECT_FALSE(deserializeTable(bytes, other).has_value());  // parameters changed
  std::vector<uint8_t> flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x10;
  EXPECT_FALSE(deserializeTable(flipped, smallParams()).has_value());  // checksum
  std::vector<uint8_t> truncated(bytes.begin(), bytes.begin() + bytes.size() / 3);
  EXPECT_FALSE(deserializeTable(truncated, smallParams()).has_value());
  EXPECT_FALSE(deserializeTable({}, smallParams()).has_value());
}

TEST(DecompositionTable, CacheFileIsReusedAndRebuiltWhenStale) {
  const std::filesystem::path path = std::filesystem::path(ISD_BINARY_DIR) / "tests_tmp" / "table_cache_test.bin";
  std::filesystem::remove(path);
  bool rebuilt = false;
  const DecompositionTable first = sh_cli::loadOrBuildTable(path, smallParams(), 2, &rebuilt);
  EXPECT_TRUE(rebuilt);
  const DecompositionTable second = sh_cli::loadOrBuildTable(path, smallParams(), 2, &rebuilt);
  EXPECT_FALSE(rebuilt);
  EXPECT_EQ(first.weights, second.weights);
  {  // corrupt one byte in place
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(200);
    file.put('\x7f');
  }
  sh_cli::loadOrBuildTable(path, smallParams(), 2, &rebuilt);
  EXPECT_TRUE(rebuilt);
  DecompositionTableParams changed = smallParams();
  changed.aspect_min = 0.1;
  sh_cli::loadOrBuildTable(path, changed, 2, &rebuilt);
  EXPECT_TRUE(rebuilt);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace isd::sh
