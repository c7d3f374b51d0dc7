#include "render/residual_detail.h"

#include <algorithm>
#include <cmath>

namespace isd::render {
namespace {

int levelSize(int size, int level) { return std::max(1, size >> level); }

// One axis of a bilinear lookup at the level-0 texel centres: the two coarse texels and the
// weight of the second, as Vulkan's linear filter picks them (texel centres at (i + 1/2) / size).
struct Taps {
  std::vector<int> first, second;
  std::vector<float> weight;
};

Taps axisTaps(int fine_size, int coarse_size, bool wrap) {
  Taps taps;
  for (int x = 0; x < fine_size; ++x) {
    const float s = (static_cast<float>(x) + 0.5f) / static_cast<float>(fine_size) * static_cast<float>(coarse_size) - 0.5f;
    const int i = static_cast<int>(std::floor(s));
    auto address = [&](int t) {
      return wrap ? ((t % coarse_size) + coarse_size) % coarse_size : std::clamp(t, 0, coarse_size - 1);
    };
    taps.first.push_back(address(i));
    taps.second.push_back(address(i + 1));
    taps.weight.push_back(s - static_cast<float>(i));
  }
  return taps;
}

// Per level-0 texel, the largest channel difference between level 0 and level `level` sampled
// bilinearly there.
std::vector<float> reconstructionError(const std::vector<std::vector<float>>& chain, int width, int height, int level) {
  const int cw = levelSize(width, level), ch = levelSize(height, level);
  const Taps u = axisTaps(width, cw, true), v = axisTaps(height, ch, false);
  const std::vector<float>& fine = chain[0];
  const std::vector<float>& coarse = chain[level];
  std::vector<float> error(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    const size_t row0 = static_cast<size_t>(v.first[y]) * cw, row1 = static_cast<size_t>(v.second[y]) * cw;
    const float fy = v.weight[y];
    for (int x = 0; x < width; ++x) {
      const size_t a = 4 * (row0 + u.first[x]), b = 4 * (row0 + u.second[x]);
      const size_t c = 4 * (row1 + u.first[x]), d = 4 * (row1 + u.second[x]);
      const float fx = u.weight[x];
      const size_t here = static_cast<size_t>(y) * width + x;
      float worst = 0.0f;
      for (int k = 0; k < 3; ++k) {
        const float top = coarse[a + k] + fx * (coarse[b + k] - coarse[a + k]);
        const float bottom = coarse[c + k] + fx * (coarse[d + k] - coarse[c + k]);
        worst = std::max(worst, std::abs(fine[4 * here + k] - (top + fy * (bottom - top))));
      }
      error[here] = worst;
    }
  }
  return error;
}

// Minimum of `per_texel` (level 0) over the level-0 texels of each level-j texel.
std::vector<int8_t> texelMinimum(const std::vector<int8_t>& per_texel, int width, int height, int level) {
  const int cw = levelSize(width, level), ch = levelSize(height, level);
  std::vector<int8_t> own(static_cast<size_t>(cw) * ch, INT8_MAX);
  for (int y = 0; y < height; ++y) {
    const int j = std::min(ch - 1, static_cast<int>((y + 0.5) * ch / height));
    for (int x = 0; x < width; ++x) {
      const int i = std::min(cw - 1, static_cast<int>((x + 0.5) * cw / width));
      int8_t& m = own[static_cast<size_t>(j) * cw + i];
      m = std::min(m, per_texel[static_cast<size_t>(y) * width + x]);
    }
  }
  return own;
}

}  // namespace

std::vector<std::vector<int8_t>> residualDetailLevels(const std::vector<std::vector<float>>& mip_chain, int width,
                                                      int height, const ResidualDetailThresholds& thresholds) {
  const size_t texels = static_cast<size_t>(width) * height;
  // Per level-0 texel: the bright mark, or the deepest level such that it and every finer one are
  // within the smooth budget there.
  std::vector<int8_t> detail(texels, 0);
  const int deepest = std::min<int>(kMaxResidualDetailLevel, static_cast<int>(mip_chain.size()) - 1);
  std::vector<bool> alive(texels, thresholds.smooth > 0.0f);
  size_t alive_count = thresholds.smooth > 0.0f ? texels : 0;
  // Level 1 is needed for the bright mark; deeper ones only while some texel is still smooth.
  for (int k = 1; k <= deepest && (alive_count > 0 || (k == 1 && thresholds.bright > 0.0f)); ++k) {
    const std::vector<float> error = reconstructionError(mip_chain, width, height, k);
    alive_count = 0;
    for (size_t i = 0; i < texels; ++i) {
      if (k == 1 && thresholds.bright > 0.0f && error[i] > thresholds.bright) detail[i] = kBrightResidualDetail;
      alive[i] = alive[i] && error[i] <= thresholds.smooth;
      if (alive[i]) detail[i] = static_cast<int8_t>(k), ++alive_count;
    }
  }
  std::vector<std::vector<int8_t>> levels;
  for (size_t j = 0; j < mip_chain.size(); ++j) levels.push_back(texelMinimum(detail, width, height, static_cast<int>(j)));
  return levels;
}

}  // namespace isd::render
