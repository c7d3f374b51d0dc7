// The compute-shader FMA yardstick counts only work it does: every invocation's sum equals the
// closed form after exactly the counted steps (a shader truncated by llvmpipe's loop limiter, or
// one whose loop the compiler folded, would miss it), and bad sizes are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "image/render_fixture.h"
#include "render/fma_peak_pass.h"
#include "shared.h"

namespace isd {
namespace {

TEST(FmaShader, EveryInvocationRunsExactlyItsCountedSteps) {
  render::FmaShaderPass pass(test::sharedContext());
  // Up to the measurement's own 4096 steps: far beyond, the chains sit at their fixed point and
  // the sum no longer tells the step count.
  for (uint32_t steps : {32u, 1024u, 4096u}) {
    SCOPED_TRACE(steps);
    render::FmaShaderRun run = pass.run(3, steps);
    ASSERT_EQ(run.sums.size(), 3u * shared::kFmaShaderGroupSize);
    const double expected = render::fmaShaderExpectedSum(steps);
    // One unroll group of steps more or fewer would move the sum by far more than the tolerance.
    const double neighbour = std::abs(render::fmaShaderExpectedSum(steps + shared::kFmaShaderUnroll) - expected);
    ASSERT_GT(neighbour, 1e-4 * expected);
    for (float sum : run.sums) ASSERT_NEAR(sum, expected, 1e-5 * expected);
    EXPECT_DOUBLE_EQ(run.gflop, 2.0 * shared::kFmaShaderChains * 3 * shared::kFmaShaderGroupSize * steps * 1e-9);
    EXPECT_GE(run.ms, 0.0);
  }
}

TEST(FmaShader, RefusesStepsItCannotCount) {
  render::FmaShaderPass pass(test::sharedContext());
  for (uint32_t steps : {0u, 33u, 16416u}) {
    try {
      pass.run(1, steps);
      ADD_FAILURE() << steps << " steps accepted";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), ExitCode::kInternal);
    }
  }
}

}  // namespace
}  // namespace isd
