// How coarsely the residual pass may sample E - E_L over a footprint (docs/method.md "Full
// frequency"). Away from a sun or a window edge the residual is smooth: what the Hann window took
// from bands <= L, plus weak high bands. There a coarse mip level, bilinearly reconstructed, is
// the map to within a small radiance, and taps spaced at that level's texel integrate the
// footprint as well as taps a level-0 texel apart, at a fraction of the lookups.
#pragma once

#include <cstdint>
#include <vector>

#include "shared.h"

namespace isd::render {

// The coarsest level the pass is allowed to sample at. A footprint wider than this level's texel
// gets at most 8 taps per axis anyway.
constexpr int kMaxResidualDetailLevel = 8;

// Marks level-0 detail so bright that taps a level-0 texel apart would misjudge it (a light
// peaking inside a texel): the pass samples it more densely (the value is shared with the shader).
constexpr int8_t kBrightResidualDetail = static_cast<int8_t>(shared::kResidualBrightDetail);

struct ResidualDetailThresholds {
  float smooth = 0.0f;  // radiance within which a coarse level may stand for level 0 (<= 0: never)
  float bright = 0.0f;  // level 1 missing level 0 by more than this marks bright detail (<= 0: never)
};

// For every texel of every level j of `mip_chain` (RGBA levels as equirectMipChain makes them,
// level j of max(1, W >> j) x max(1, H >> j) texels), over the level-0 texel centres it covers:
//   kBrightResidualDetail if level 1, reconstructed bilinearly (u wrapping, v clamped: the
//     residual sampler's addressing), misses level 0 by more than `bright` (any channel) at one;
//   else the largest k <= kMaxResidualDetailLevel such that every level 1..k misses level 0 by at
//     most `smooth` at all of them (0 if level 1 already does not).
// The pass takes the minimum over the few level-j texels its footprint touches.
std::vector<std::vector<int8_t>> residualDetailLevels(const std::vector<std::vector<float>>& mip_chain, int width,
                                                      int height, const ResidualDetailThresholds& thresholds);

}  // namespace isd::render
