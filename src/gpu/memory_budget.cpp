#include "gpu/memory_budget.h"

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <unordered_map>

#include "core/error.h"
#include "gpu/context.h"

namespace isd::gpu {
namespace {

struct Ledger {
  std::mutex mutex;
  std::unordered_map<VkDeviceMemory, uint64_t> sizes;
  uint64_t live = 0;
  uint64_t peak = 0;
};

Ledger& ledger() {
  static Ledger instance;
  return instance;
}

uint64_t budgetOverrideBytes() {
  const char* text = std::getenv("ISD_DEVICE_MEMORY_BUDGET_MB");
  if (!text || !*text) return UINT64_MAX;
  char* end = nullptr;
  const unsigned long long mib = std::strtoull(text, &end, 10);
  if (end == text || *end != '\0')
    throw Error(ExitCode::kUsage, std::string("ISD_DEVICE_MEMORY_BUDGET_MB must be a whole number of MiB, got '") +
                                      text + "'");
  return mib > (UINT64_MAX >> 20) ? UINT64_MAX : mib << 20;
}

}  // namespace

std::string formatMiB(uint64_t bytes) {
  return std::to_string((bytes + (1u << 19)) >> 20) + " MiB";
}

uint64_t deviceMemoryBudgetBytes(const VkPhysicalDeviceMemoryProperties& properties) {
  uint64_t largest = 0;
  for (uint32_t i = 0; i < properties.memoryHeapCount; ++i)
    if (properties.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      largest = std::max<uint64_t>(largest, properties.memoryHeaps[i].size);
  return std::min(largest / 4 * 3, budgetOverrideBytes());
}

uint64_t liveDeviceMemoryBytes() {
  std::lock_guard lock(ledger().mutex);
  return ledger().live;
}

uint64_t peakDeviceMemoryBytes() {
  std::lock_guard lock(ledger().mutex);
  return ledger().peak;
}

void checkDeviceMemoryFits(const Context& context, uint64_t bytes, const std::string& what) {
  const uint64_t budget = deviceMemoryBudgetBytes(context.memoryProperties());
  const uint64_t live = liveDeviceMemoryBytes();
  if (bytes <= budget && live <= budget - bytes) return;
  throw Error(ExitCode::kDeviceLimit,
              what + " needs " + formatMiB(bytes) + " of device memory, but only " +
                  formatMiB(budget > live ? budget - live : 0) + " of the " + formatMiB(budget) + " budget on '" +
                  context.deviceName() + "' is free (" + formatMiB(live) +
                  " in use; the budget is 3/4 of the largest device-local heap, or ISD_DEVICE_MEMORY_BUDGET_MB); "
                  "use a smaller --width/--height, envmap or scene");
}

void recordDeviceAllocation(VkDeviceMemory memory, uint64_t bytes) {
  std::lock_guard lock(ledger().mutex);
  ledger().sizes[memory] = bytes;
  ledger().live += bytes;
  ledger().peak = std::max(ledger().peak, ledger().live);
}

void trackedFreeMemory(VkDevice device, VkDeviceMemory memory, const VkAllocationCallbacks* allocator) {
  {
    std::lock_guard lock(ledger().mutex);
    auto found = ledger().sizes.find(memory);
    if (found != ledger().sizes.end()) {
      ledger().live -= found->second;
      ledger().sizes.erase(found);
    }
  }
  vkFreeMemory(device, memory, allocator);
}

}  // namespace isd::gpu
