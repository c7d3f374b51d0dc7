// The ISD shader in two variants (background §8):
//  - generic: shaders/isd.comp as built, env coefficients and recurrence constants read in loops
//    (the variant for GPUs with fast uniform loads, and the cross-check);
//  - generated: the same shader with envBands() fully unrolled, recurrence constants and the
//    envmap's coefficients as literals, compiled at run time, and its table integral summed in the
//    swapped order (the rotated kernel's SH over the lobes, then one dot product with the envmap:
//    docs/method.md "ISD"). On lavapipe 22.3 this is the fast one: it has no scalar path for
//    loop-indexed buffer loads.
// Generated SPIR-V is cached on disk under a hash of its full source.
//
// Lavapipe (Mesa 22.3) compiles compute shaders as LLVM coroutines, and that compile grows
// super-linearly with the unrolled body: measured here, L = 30 builds in ~0.5 s while L = 40 did
// not finish in 10 minutes. So generated shaders stop at kMaxGeneratedDegree and higher degrees
// use the generic variant.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sh/sh_coefficients.h"

namespace isd::render {

constexpr int kMaxGeneratedDegree = 30;

// GLSL defining `vec3 bands[kLmax + 1]`, `void envBands(vec3 s)` and `bandTotal()` for these
// coefficients, unrolled (the same math as shaders/include/generic/isd_env_bands.glsl), and the
// table integral in the swapped order (ISD_KERNEL_SH: startKernel, accumulateKernel1/2,
// accumulatePair, kernelDotEnv; shaders/isd.comp says how they are used).
std::string generateEnvBandsGlsl(const sh::ShCoefficientsRGB& env);

// The generated table integral's own operation count (flops: a multiply, an add or a subtract
// is one, an FMA two), counted in the generated text for degree `lmax`: per lobe (its rotation,
// table weights, basis functions and accumulation), per mirror pair of lobes (one set of
// weights), and once per pixel (the dot product with the envmap). Issue 5 rates the pass by this
// count; its model of the paper's order is 9.3 flops per basis function per lobe.
struct GeneratedShaderWork {
  int64_t flops_first_lobe = 0;  // startKernel: assigns K
  int64_t flops_per_lobe = 0;    // accumulateKernel1
  int64_t flops_two_lobes = 0;   // accumulateKernel2
  int64_t flops_per_pair = 0;    // accumulatePair
  int64_t flops_per_pixel = 0;   // kernelDotEnv
  // A table pixel over `directions` lobes, mirror pairs or not (shaders/isd.comp tableIntegral).
  int64_t flopsPerPixel(int directions, bool mirror_pairs) const {
    const int64_t rest = directions - 1;
    return flops_per_pixel + flops_first_lobe +
           (mirror_pairs ? rest / 2 * flops_per_pair : rest / 2 * flops_two_lobes + rest % 2 * flops_per_lobe);
  }
};
GeneratedShaderWork generatedShaderWork(int lmax);

struct GeneratedShader {
  std::vector<uint32_t> spirv;
  bool from_cache = false;
  double generate_ms = 0;  // source generation + compilation (0 when cached)
};

// The generated ISD shader for `env`; `cache_dir` empty disables the cache.
GeneratedShader generatedIsdShader(const sh::ShCoefficientsRGB& env, const std::filesystem::path& cache_dir);

// FNV-1a, 64 bits: cache keys (not security).
uint64_t fnv1a64(const std::string& bytes);

}  // namespace isd::render
