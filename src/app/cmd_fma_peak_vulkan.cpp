// `isd fma-peak --vulkan`: the FMA throughput of a compute shader on the Vulkan device.
#include <cstdio>

#include "app/commands.h"
#include "core/error.h"
#include "gpu/context.h"
#include "render/fma_peak_pass.h"
#include "shared.h"

namespace isd::app {

void printShaderFmaPeak(const std::string& device_substring, int trials) {
  gpu::ContextOptions options;
  options.device_substring = device_substring;
  gpu::Context context(options);
  render::ShaderFmaPeak peak = render::measureShaderFmaPeak(context, trials);
  // A sum off its closed form means the shader did not run every counted FMA (llvmpipe's loop
  // limiter truncates silently, docs/method.md): no figure then.
  if (!(peak.worst_sum_error < 1e-4))
    throw Error(ExitCode::kInternal, "the FMA shader's sums are off their closed form by " +
                                         std::to_string(peak.worst_sum_error) + " (relative): its rate is not reported");
  std::printf("compute shader on %s: %.1f GFLOP/s (%u workgroups of %d invocations, %u steps of %d chains, median "
              "of %d dispatches of %.1f ms; sums within %.1e of their closed form)\n",
              context.deviceName().c_str(), peak.gflops, peak.workgroups, shared::kFmaShaderGroupSize, peak.steps,
              shared::kFmaShaderChains, trials, peak.median_ms,
              peak.worst_sum_error);
}

}  // namespace isd::app
