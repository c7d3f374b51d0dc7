// Tabulated decompositions Lambda(sigma_major, aspect) for one degree L (docs/math.md "Table").
//
// Grid: sigma_major log-spaced over [sigma_min, sigma_max] (sigma_count columns), aspect =
// sigma_minor/sigma_major linear over [aspect_min, 1] (aspect_count rows; the last row is aspect 1,
// the isotropic kernel; a log-spaced aspect axis was measured and gained only 0.24% -> 0.17%
// worst interpolation error at L = 15, not worth a second convention). lambda is linear in the
// kernel coefficients, so bilinear interpolation of the weights is exactly a blend of tabulated
// kernels. Lookup rules:
//  - sigma_major above sigma_max or aspect outside [aspect_min, 1]: clamped to the grid.
//  - sigma_major below sigma_min: linear in sigma^2 between the delta kernel (sigma = 0, whose
//    integral is E_L(r)) and the first grid column, since a Gaussian of width sigma scales band
//    l by ~exp(-l(l+1) sigma^2/2), i.e. linearly in sigma^2 to first order.
//
// GPU layout (weights as float, what the ISD pass uploads):
//   cell(i_sigma, i_aspect) = i_aspect * sigma_count + i_sigma; the delta kernel is cell
//   sigma_count * aspect_count (one extra cell at the end);
//   i_sigma position  = (ln sigma_major - ln sigma_min) / (ln sigma_max - ln sigma_min) * (sigma_count-1)
//   i_aspect position = (aspect - aspect_min) / (1 - aspect_min) * (aspect_count - 1)
//   weight(cell, l, m) = gpu_weights[(cell * (L+1) + l) * D + m] = pi_l lambda_l^m
//   for the direction d_m of DecompositionTable::directions (D of them, canonical frame: 2L+1,
//   or 2 floor(L/2) + 1 for the default mirror pairs);
//   no window folded in (the window is in the environment coefficients);
//   square-prefix tables have zeros at m >= 2l+1.
//   I = sum_l sum_m weight(l, m) E_l(R d_m), R = [major | minor | centre] in the SH frame.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sh/decomposition.h"
#include "sh/directions.h"

namespace isd::sh {

struct DecompositionTableParams {
  int lmax = 15;
  int sigma_count = 64;
  int aspect_count = 32;
  double sigma_min = 0.005;                  // radians (0.29 degrees)
  double sigma_max = 1.6;                    // radians (92 degrees, past a hemisphere's half-width)
  double aspect_min = 0.05;
  DirectionUsage usage = kDefaultUsage;
  bool operator==(const DecompositionTableParams&) const = default;
};

// Throws isd::Error(kUsage) for counts < 2, non-finite or unordered ranges, aspect_min outside
// (0, 1), or lmax outside [0, kMaxDirectionDegree].
void validateTableParams(const DecompositionTableParams& params);

struct DecompositionTable {
  DecompositionTableParams params;
  std::vector<Vec3> directions;  // D = 2L+1, or 2 floor(L/2) + 1 mirror pairs; canonical kernel frame
  std::vector<double> weights;   // (cells + 1) * (L+1) * D, layout above, double
  double worst_convergence = 0.0;  // max kernel-coefficient quadrature convergence over cells

  int cellCount() const { return params.sigma_count * params.aspect_count; }
  int deltaCell() const { return cellCount(); }
  int weightsPerCell() const { return (params.lmax + 1) * static_cast<int>(directions.size()); }
  double gridSigma(int i_sigma) const;
  double gridAspect(int i_aspect) const;
  // The float copy the GPU reads, same layout.
  std::vector<float> gpuWeights() const;
  // Packed float xyz of the directions (3 floats each), what the GPU reads.
  std::vector<float> gpuDirections() const;
  // Interpolated weights (layout of ZonalWeights) for a kernel shape; throws kUsage for NaN or
  // non-positive widths or sigma_minor > sigma_major.
  ZonalWeights lookup(double sigma_major, double aspect) const;
};

// Builds the table with directionsFor(params.lmax, params.usage) on `threads` threads (0: hardware threads).
DecompositionTable buildDecompositionTable(const DecompositionTableParams& params, int threads = 0);

// Binary cache format (little-endian, docs/math.md):
//   char magic[8] = "ISDZTAB\0"; uint32 version = 1; int32 lmax, sigma_count, aspect_count,
//   usage (0 square prefix, 1 minimum norm, 2 mirror pairs); float64 sigma_min, sigma_max, aspect_min, worst_convergence; uint64 direction_hash
//   (FNV-1a of the direction doubles); uint64 direction_count, weight_count; then the direction
//   doubles (xyz) and the weight doubles; then uint64 FNV-1a-64 checksum of everything before it.
std::vector<uint8_t> serializeTable(const DecompositionTable& table);
// nullopt when the bytes are not a valid table for exactly these params and this direction set
// (wrong magic/version/params/direction hash, truncated, or checksum mismatch): rebuild then.
std::optional<DecompositionTable> deserializeTable(const std::vector<uint8_t>& bytes,
                                                   const DecompositionTableParams& expected);

uint64_t fnv1a64(const void* data, size_t size, uint64_t hash = 0xcbf29ce484222325ull);

}  // namespace isd::sh
