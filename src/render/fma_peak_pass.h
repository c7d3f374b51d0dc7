// The FMA throughput a compute shader reaches on the Vulkan device (shaders/fma_peak.comp): the
// driver's own ceiling for arithmetic, to set beside the CPU's FMA peak (core/fma_peak.h) and the
// ISD pass's rate. Fence-timed, as every compute pass here (lavapipe's compute timestamps are wrong).
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/context.h"
#include "render/compute_pass.h"

namespace isd::render {

struct FmaShaderRun {
  double ms = 0;             // submit to fence
  double gflop = 0;          // the flops the dispatch did (2 per chain step)
  std::vector<float> sums;   // per invocation, the sum of its chains
};

class FmaShaderPass {
 public:
  explicit FmaShaderPass(gpu::Context& context);

  // `workgroups` groups of shared::kFmaShaderGroupSize invocations, `steps` per chain (a multiple
  // of shared::kFmaShaderUnroll, at most 16384).
  FmaShaderRun run(uint32_t workgroups, uint32_t steps);

 private:
  gpu::Context& context_;
  ComputePass pass_;
};

// The sum an invocation's chains reach after `steps` (closed form, in double).
double fmaShaderExpectedSum(uint32_t steps);

struct ShaderFmaPeak {
  double gflops = 0;  // median over the trials
  uint32_t workgroups = 0, steps = 0;
  double median_ms = 0;
  double worst_sum_error = 0;  // largest relative deviation of any invocation's sum from the closed form
};

// Grows the dispatch until one takes at least `min_ms`, then the median of `trials` dispatches.
ShaderFmaPeak measureShaderFmaPeak(gpu::Context& context, int trials, double min_ms = 40.0);

}  // namespace isd::render
