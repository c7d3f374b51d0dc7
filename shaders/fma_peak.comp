#version 460
#extension GL_GOOGLE_include_directive : require
// The FMA throughput a compute shader reaches on this device: independent chains of fma() per
// invocation, nothing else, so the gap between this and the CPU's own FMA peak (`isd fma-peak`)
// is what the driver leaves on the table before any real shader's work. Each invocation writes
// the sum of its chains, which the host checks against the closed form (every counted FMA ran).
//
// The shape is the fastest of those measured on llvmpipe (docs/method.md "What llvmpipe makes
// of arithmetic"): eight chains, so they stay in registers, and 32 steps of each per loop
// iteration, since every loop iteration costs llvmpipe an execution-mask update and test.
#include "shared.h"

layout(local_size_x = kFmaShaderGroupSize) in;
layout(push_constant) uniform Push { FmaShaderPush push; };
layout(std430, set = 0, binding = kBindingFmaShaderSums) writeonly buffer Sums { float sums[]; };

#define STEP                            \
  x0 = fma(x0, kFmaShaderA, kFmaShaderB); \
  x1 = fma(x1, kFmaShaderA, kFmaShaderB); \
  x2 = fma(x2, kFmaShaderA, kFmaShaderB); \
  x3 = fma(x3, kFmaShaderA, kFmaShaderB); \
  x4 = fma(x4, kFmaShaderA, kFmaShaderB); \
  x5 = fma(x5, kFmaShaderA, kFmaShaderB); \
  x6 = fma(x6, kFmaShaderA, kFmaShaderB); \
  x7 = fma(x7, kFmaShaderA, kFmaShaderB);
#define STEP4 STEP STEP STEP STEP
#define STEP32 STEP4 STEP4 STEP4 STEP4 STEP4 STEP4 STEP4 STEP4

void main() {
  // x_c = c / kFmaShaderChains, c = 0..7 (kFmaShaderChains is 8, kFmaShaderUnroll 32: shared.h)
  float x0 = 0.0, x1 = 0.125, x2 = 0.25, x3 = 0.375, x4 = 0.5, x5 = 0.625, x6 = 0.75, x7 = 0.875;
  for (int n = 0; n < push.steps.x / kFmaShaderUnroll; ++n) {
    STEP32
  }
  sums[gl_GlobalInvocationID.x] = ((x0 + x1) + (x2 + x3)) + ((x4 + x5) + (x6 + x7));
}
