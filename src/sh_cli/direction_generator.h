// Offline generator of src/sh/direction_data.inc, the shipped direction sets (`isd sh directions`).
#pragma once

#include <cstdint>
#include <filesystem>

namespace isd::sh_cli {

// Builds every shipped set (sh::shippedDegrees()) with sh::buildDirectionSet(L, seed,
// polish_iterations) on `threads` threads, prints the worst condition number per L, and writes
// the C initialiser list that src/sh/directions.cpp includes.
void writeDirectionData(const std::filesystem::path& path, uint64_t seed, int polish_iterations, int threads);

}  // namespace isd::sh_cli
