// The residual pass's detail levels (render/residual_detail.h), checked against a brute-force
// evaluation of their definition written here from the sampler's rules, with its own bilinear
// lookup.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "render/residual_detail.h"
#include "render/residual_pass.h"

namespace isd::test {
namespace {

// Level `level` of the chain sampled bilinearly at normalised (s, t), u repeating, v clamped to
// the edge, as VK_FILTER_LINEAR with those address modes does.
double sampleLevel(const std::vector<std::vector<float>>& chain, int width, int height, int level, double s, double t,
                   int channel) {
  const int w = std::max(1, width >> level), h = std::max(1, height >> level);
  const double x = s * w - 0.5, y = t * h - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y);
  auto texel = [&](double i, double j) {
    const int ii = static_cast<int>(std::fmod(std::fmod(i, w) + w, w));
    const int jj = std::clamp(static_cast<int>(j), 0, h - 1);
    return double(chain[level][4 * (static_cast<size_t>(jj) * w + ii) + channel]);
  };
  const double fx = x - x0, fy = y - y0;
  return (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
         fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

// The definition, directly: for a level-j texel, bright (-1) if level 1 misses level 0 by more
// than `bright` at a level-0 texel centre inside it, else the largest k such that every level
// 1..k is within `budget` of level 0 at every one of them.
int bruteForceDetail(const std::vector<std::vector<float>>& chain, int width, int height, int j, int i_j, int j_j,
                     float budget, float bright) {
  const int wj = std::max(1, width >> j), hj = std::max(1, height >> j);
  const int deepest = std::min<int>(render::kMaxResidualDetailLevel, static_cast<int>(chain.size()) - 1);
  int detail = deepest;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double s = (x + 0.5) / width, t = (y + 0.5) / height;
      if (static_cast<int>(s * wj) != i_j || static_cast<int>(t * hj) != j_j) continue;
      for (int c = 0; c < 3; ++c)
        if (bright > 0 && std::abs(sampleLevel(chain, width, height, 1, s, t, c) -
                                   chain[0][4 * (static_cast<size_t>(y) * width + x) + c]) > bright)
          return render::kBrightResidualDetail;
      for (int k = 1; k <= detail; ++k) {
        bool within = true;
        for (int c = 0; c < 3; ++c)
          within = within && std::abs(sampleLevel(chain, width, height, k, s, t, c) -
                                      chain[0][4 * (static_cast<size_t>(y) * width + x) + c]) <= budget;
        if (!within) {
          detail = k - 1;
          break;
        }
      }
    }
  return detail;
}

// A smooth map with one sharp spot: the spot forces level 0 near it, the smooth rest allows coarse
// levels, and the wrap in u and the clamp in v are both exercised at the map's edges.
ImageRGB smoothMapWithASpot(int width, int height) {
  ImageRGB image(width, height);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> noise(-1e-4f, 1e-4f);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double phase = 2.0 * M_PI * (x + 0.5) / width, theta = M_PI * (y + 0.5) / height;
        image.texels[3 * (static_cast<size_t>(y) * width + x) + c] =
            static_cast<float>(0.3 * std::cos(phase + c) * std::sin(theta) + 0.2 * std::cos(2.0 * theta)) + noise(random);
      }
  image.texels[3 * (static_cast<size_t>(height / 3) * width + width - 2)] += 5.0f;
  return image;
}

// Checks every texel of every level against the definition; returns the lowest and highest value.
std::pair<int, int> checkAgainstDefinition(const std::vector<std::vector<float>>& chain, int width, int height,
                                           float budget, float bright) {
  const std::vector<std::vector<int8_t>> detail = render::residualDetailLevels(chain, width, height, {budget, bright});
  int lowest = 99, highest = -99;
  if (detail.size() != chain.size()) {
    ADD_FAILURE() << detail.size() << " detail levels for " << chain.size() << " mip levels";
    return {lowest, highest};
  }
  for (size_t j = 0; j < detail.size(); ++j) {
    const int wj = std::max(1, width >> j), hj = std::max(1, height >> j);
    if (detail[j].size() != static_cast<size_t>(wj) * hj) {
      ADD_FAILURE() << "level " << j << " has " << detail[j].size() << " texels";
      return {lowest, highest};
    }
    for (int y = 0; y < hj; ++y)
      for (int x = 0; x < wj; ++x) {
        const int expected = bruteForceDetail(chain, width, height, static_cast<int>(j), x, y, budget, bright);
        EXPECT_EQ(detail[j][static_cast<size_t>(y) * wj + x], expected) << "level " << j << " texel " << x << "," << y;
        lowest = std::min(lowest, expected), highest = std::max(highest, expected);
      }
  }
  return {lowest, highest};
}

TEST(ResidualDetail, MatchesItsDefinitionTexelByTexel) {
  const int width = 64, height = 32;
  const std::vector<std::vector<float>> chain = render::equirectMipChain(smoothMapWithASpot(width, height));
  // The map has both a spot that needs level 0 and smooth parts that a coarse level holds.
  const auto [lowest, highest] = checkAgainstDefinition(chain, width, height, 0.01f, 0.0f);
  EXPECT_EQ(lowest, 0);
  EXPECT_GE(highest, 2);
}

// The spot (+5 on one texel) is bright against a threshold of 1: it and the texels whose level-1
// reconstruction it pulls up are marked, the rest keep their levels.
TEST(ResidualDetail, MarksBrightDetailAsItsDefinitionSays) {
  const int width = 64, height = 32;
  const std::vector<std::vector<float>> chain = render::equirectMipChain(smoothMapWithASpot(width, height));
  const auto [lowest, highest] = checkAgainstDefinition(chain, width, height, 0.01f, 1.0f);
  EXPECT_EQ(lowest, render::kBrightResidualDetail);
  EXPECT_GE(highest, 2);
  const std::vector<std::vector<int8_t>> detail = render::residualDetailLevels(chain, width, height, {0.01f, 1.0f});
  size_t bright = 0;
  for (int8_t d : detail[0]) bright += d == render::kBrightResidualDetail;
  EXPECT_GE(bright, 1u);
  EXPECT_LE(bright, 16u);  // the spot's own texel and the few its level-1 texel's bilinear reach covers
  // Plain runs (no smooth budget) still mark it.
  const std::vector<std::vector<int8_t>> plain = render::residualDetailLevels(chain, width, height, {0.0f, 1.0f});
  EXPECT_EQ(*std::min_element(plain[0].begin(), plain[0].end()), render::kBrightResidualDetail);
  EXPECT_EQ(*std::max_element(plain[0].begin(), plain[0].end()), 0);
}

TEST(ResidualDetail, ConstantMapTakesTheDeepestLevelEverywhere) {
  ImageRGB constant(32, 16);
  for (float& v : constant.texels) v = -0.25f;
  const std::vector<std::vector<float>> chain = render::equirectMipChain(constant);
  const std::vector<std::vector<int8_t>> detail = render::residualDetailLevels(chain, 32, 16, {1e-6f, 0.0f});
  const int deepest = std::min<int>(render::kMaxResidualDetailLevel, static_cast<int>(chain.size()) - 1);
  for (const auto& level : detail)
    for (int8_t d : level) EXPECT_EQ(d, deepest);
}

TEST(ResidualDetail, NoBudgetKeepsLevelZero) {
  const std::vector<std::vector<float>> chain = render::equirectMipChain(smoothMapWithASpot(32, 16));
  for (float budget : {0.0f, -1.0f})
    for (const auto& level : render::residualDetailLevels(chain, 32, 16, {budget, 0.0f}))
      for (int8_t d : level) EXPECT_EQ(d, 0);
}

}  // namespace
}  // namespace isd::test
