// From the math core's decomposition table (src/sh) to the ISD pass's GPU layout, with the
// table's disk cache. Tables depend on L, the direction set and the grid only, not on the envmap.
#pragma once

#include <string>

#include <filesystem>

#include "render/renderer.h"
#include "sh/sh_coefficients.h"

namespace isd::render {

constexpr int kMaxIsdDegree = 40;

struct IsdTableTiming {
  double ms = 0;
  std::string description;  // "built" / "read from cache FILE", grid size
};

// The degree-L table of `usage`'s decomposition (the default mirror pairs, or the general 2L+1
// sets: `--isd-directions general`), read from the cache or built.
IsdSetup makeIsdSetup(int lmax, const sh::ShCoefficientsRGB& env, IsdVariant variant, sh::DirectionUsage usage,
                      IsdTableTiming* timing);


}  // namespace isd::render
