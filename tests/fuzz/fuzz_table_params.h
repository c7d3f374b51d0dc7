// The decomposition-table parameters the table_cache fuzz target and its seed share: a 2 x 2 grid
// at L = 2, so deserializing (which recomputes the direction set for L) stays cheap per input.
#pragma once

#include "sh/decomposition_table.h"

namespace isd::fuzz {

inline sh::DecompositionTableParams fuzzTableParams() {
  sh::DecompositionTableParams params;
  params.lmax = 2;
  params.sigma_count = 2;
  params.aspect_count = 2;
  return params;
}

}  // namespace isd::fuzz
