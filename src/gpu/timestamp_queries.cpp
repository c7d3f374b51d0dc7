#include "gpu/timestamp_queries.h"

#include <vector>

#include "core/error.h"
#include "gpu/vk_check.h"

namespace isd::gpu {

TimestampQueries::TimestampQueries(const Context& context, uint32_t pairs) : context_(context), pairs_(pairs) {
  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &family_count, families.data());
  const uint32_t valid_bits = context.queueFamily() < family_count ? families[context.queueFamily()].timestampValidBits : 0;
  period_ns_ = context.properties().limits.timestampPeriod;
  supported_ = pairs > 0 && valid_bits > 0 && period_ns_ > 0.0;
  if (!supported_) return;
  valid_mask_ = valid_bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << valid_bits) - 1;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2 * pairs;
  VkQueryPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateQueryPool(context.device(), &info, nullptr, &pool));
  pool_ = DeviceHandle<VkQueryPool>(context.device(), pool, vkDestroyQueryPool);
}

void TimestampQueries::recordReset(VkCommandBuffer cmd) const {
  if (supported_) vkCmdResetQueryPool(cmd, pool_.get(), 0, 2 * pairs_);
}

void TimestampQueries::recordBegin(VkCommandBuffer cmd, uint32_t index) const {
  if (!supported_) return;
  if (index >= pairs_) throw Error(ExitCode::kInternal, "timestamp pair " + std::to_string(index) + " out of range");
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_.get(), 2 * index);
}

void TimestampQueries::recordEnd(VkCommandBuffer cmd, uint32_t index) const {
  if (!supported_) return;
  if (index >= pairs_) throw Error(ExitCode::kInternal, "timestamp pair " + std::to_string(index) + " out of range");
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_.get(), 2 * index + 1);
}

double TimestampQueries::sumMs(uint32_t count) const {
  if (!supported_ || count == 0) return 0.0;
  if (count > pairs_) throw Error(ExitCode::kInternal, "more timestamp pairs read than recorded");
  std::vector<uint64_t> ticks(2 * count);
  VK_CHECK(vkGetQueryPoolResults(context_.device(), pool_.get(), 0, 2 * count, ticks.size() * sizeof(uint64_t),
                                 ticks.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  double ns = 0.0;
  for (uint32_t i = 0; i < count; ++i)
    ns += static_cast<double>((ticks[2 * i + 1] - ticks[2 * i]) & valid_mask_) * period_ns_;
  return ns * 1e-6;
}

}  // namespace isd::gpu
