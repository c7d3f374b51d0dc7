// How much device memory this process may allocate, and how much it holds now.
//
// Budget: 3/4 of the largest DEVICE_LOCAL heap (VkPhysicalDeviceMemoryProperties). On lavapipe
// that heap is system RAM, shared with the process itself, so the whole heap is never usable; on
// discrete GPUs the quarter left covers the driver's own use. ISD_DEVICE_MEMORY_BUDGET_MB lowers
// the budget (never raises it): a test hook for "the device is too small", and a way to keep a run
// inside a share of a machine.
//
// Every allocation the project makes goes through Context::allocateMemory, which checks
// live + request <= budget first and throws isd::Error(kDeviceLimit) naming what it was for, so an
// oversized request never reaches VK_ERROR_OUT_OF_DEVICE_MEMORY or the OOM killer. Freed memory
// is subtracted by trackedFreeMemory, the destroy function of every allocation's handle.
#pragma once

#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

namespace isd::gpu {

class Context;

uint64_t deviceMemoryBudgetBytes(const VkPhysicalDeviceMemoryProperties& properties);

// Bytes of device memory the project's allocations hold now, in this process (all contexts).
uint64_t liveDeviceMemoryBytes();
// The most that was ever live at once, since the process started.
uint64_t peakDeviceMemoryBytes();

// Throws isd::Error(kDeviceLimit) when `bytes` more would not fit in the budget, with the
// numbers and `what` in the message.
void checkDeviceMemoryFits(const Context& context, uint64_t bytes, const std::string& what);

// Record an allocation made / the free function for DeviceHandle<VkDeviceMemory>.
void recordDeviceAllocation(VkDeviceMemory memory, uint64_t bytes);
void trackedFreeMemory(VkDevice device, VkDeviceMemory memory, const VkAllocationCallbacks* allocator);

std::string formatMiB(uint64_t bytes);

}  // namespace isd::gpu
