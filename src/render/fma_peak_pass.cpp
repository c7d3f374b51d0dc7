#include "render/fma_peak_pass.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "core/fma_peak.h"
#include "gpu/buffer.h"
#include "shaders/fma_peak_comp.spv.h"
#include "shared.h"

namespace isd::render {
namespace {

constexpr std::array<VkDescriptorSetLayoutBinding, 1> kBindings{{
    computeBinding(shared::kBindingFmaShaderSums, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
}};

}  // namespace

FmaShaderPass::FmaShaderPass(gpu::Context& context)
    : context_(context), pass_(context, kSpirv_fma_peak_comp, kBindings, sizeof(shared::FmaShaderPush)) {}

FmaShaderRun FmaShaderPass::run(uint32_t workgroups, uint32_t steps) {
  if (workgroups == 0 || workgroups > (1u << 22) || steps == 0 || steps > 16384 ||
      steps % shared::kFmaShaderUnroll != 0)
    throw Error(ExitCode::kInternal, "FMA shader: workgroups must be in 1..2^22 and steps a multiple of " +
                                         std::to_string(shared::kFmaShaderUnroll) + " in 1..16384");
  const uint32_t invocations = workgroups * static_cast<uint32_t>(shared::kFmaShaderGroupSize);
  gpu::Buffer sums(context_, invocations * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                   gpu::Buffer::Memory::kHostVisible);
  pass_.descriptors().writeBuffer(shared::kBindingFmaShaderSums, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sums.get(),
                                  sums.size());
  shared::FmaShaderPush push{glm::ivec4(static_cast<int>(steps), 0, 0, 0)};
  static_assert(shared::kFmaShaderGroupSize == shared::kTileSize * shared::kTileSize);
  FmaShaderRun run;
  run.ms = context_.submitAndWait([&](VkCommandBuffer cmd) {
    // One row of workgroups: ComputePass::record takes pixels, kTileSize^2 invocations a group.
    const uint32_t tile = shared::kTileSize;
    pass_.record(cmd, std::as_bytes(std::span(&push, 1)), workgroups * tile, tile);
    VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                         nullptr, 0, nullptr);
  });
  run.gflop = 2.0 * shared::kFmaShaderChains * static_cast<double>(invocations) * steps * 1e-9;
  run.sums.resize(invocations);
  std::memcpy(run.sums.data(), sums.mapped(), invocations * sizeof(float));
  return run;
}

double fmaShaderExpectedSum(uint32_t steps) {
  // The shader's chains start at c / kFmaShaderChains, as fmaStart(c, kFmaShaderChains).
  return fmaChainsClosedFormSum(shared::kFmaShaderA, shared::kFmaShaderB, shared::kFmaShaderChains, steps);
}

ShaderFmaPeak measureShaderFmaPeak(gpu::Context& context, int trials, double min_ms) {
  FmaShaderPass pass(context);
  ShaderFmaPeak peak;
  peak.steps = 4096;
  peak.workgroups = 64;
  pass.run(peak.workgroups, peak.steps);  // warm-up: a first dispatch can be slow for reasons of its own
  // Grow the dispatch until it is long enough to time (a real GPU needs far more than lavapipe),
  // within the device's workgroup count along x; a device that ends the growth early is timed at
  // its largest dispatch.
  const uint32_t most = std::min(1u << 22, context.properties().limits.maxComputeWorkGroupCount[0]);
  while (pass.run(peak.workgroups, peak.steps).ms < min_ms && 2 * peak.workgroups <= most) peak.workgroups *= 2;
  const double expected = fmaShaderExpectedSum(peak.steps);
  std::vector<double> rates, times;
  for (int t = 0; t < trials; ++t) {
    FmaShaderRun run = pass.run(peak.workgroups, peak.steps);
    rates.push_back(run.gflop / (run.ms * 1e-3));
    times.push_back(run.ms);
    for (float sum : run.sums)
      peak.worst_sum_error = std::max(peak.worst_sum_error, std::abs(sum - expected) / expected);
  }
  std::sort(rates.begin(), rates.end());
  std::sort(times.begin(), times.end());
  peak.gflops = rates[rates.size() / 2];
  peak.median_ms = times[times.size() / 2];
  return peak;
}

}  // namespace isd::render
