// The Vulkan instance, physical-device choice, logical device, its one queue and a command pool.
// Headless unless ContextOptions asks for window-system extensions (the viewer does). Device choice prefers discrete, then
// integrated, virtual and finally CPU (lavapipe) devices, optionally filtered by a name substring.
// Validation layers (with synchronization validation) are on in debug builds and when
// ISD_VALIDATION=1; every message is printed and counted, and with ISD_VALIDATION_FATAL=1 (which
// also turns them on) a message makes checkValidation() throw, which is how tests fail on
// validation errors.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/handle.h"

namespace isd::gpu {

struct ContextOptions {
  std::string device_substring;  // empty: best device by type
  bool force_validation = false;
  bool quiet = false;            // no device line on stdout
  // For presentation (src/view): the surface extensions a window system needs, VK_KHR_swapchain,
  // and a test that a device's queue family can present to it. Empty: headless.
  std::vector<std::string> instance_extensions;
  std::vector<std::string> device_extensions;
  std::function<bool(VkInstance, VkPhysicalDevice, uint32_t queue_family)> can_present;
};

class Context {
 public:
  explicit Context(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkDevice device() const { return device_; }
  VkPhysicalDevice physicalDevice() const { return physical_device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceFeatures& enabledFeatures() const { return enabled_features_; }
  bool isCpuDevice() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }
  std::string deviceName() const { return properties_.deviceName; }
  bool validationEnabled() const { return validation_enabled_; }
  const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memory_properties_; }

  // A memory type index with all `required` flags, preferring one that also has `preferred`.
  // Returns UINT32_MAX when none has the required flags.
  uint32_t findMemoryType(uint32_t type_bits, VkMemoryPropertyFlags required,
                          VkMemoryPropertyFlags preferred = 0) const;

  // Allocates memory for `requirements` from a type with `required` flags (preferring `preferred`);
  // throws isd::Error(kDeviceLimit) naming `what` when the device has no such type, when the
  // request does not fit the memory budget (gpu/memory_budget.h) or the driver is out of memory.
  DeviceHandle<VkDeviceMemory> allocateMemory(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                                              VkMemoryPropertyFlags preferred, const char* what) const;

  // Records commands into a fresh primary command buffer, submits it and waits on a fence.
  // Returns the wall time from submit to fence signal, in milliseconds (on lavapipe the only
  // trustworthy timer for compute work; see background §8).
  double submitAndWait(const std::function<void(VkCommandBuffer)>& record);

  size_t validationMessageCount() const { return validation_messages_.load(); }
  // Throws isd::Error(kValidation) when messages were reported and ISD_VALIDATION_FATAL is set.
  void checkValidation(const char* stage) const;

  // Called by the debug messenger; public only for the C callback.
  void reportValidationMessage(const char* message);

 private:
  void createInstance(bool want_validation, const std::vector<std::string>& extra_extensions);
  void pickPhysicalDevice(const ContextOptions& options);
  void createDevice(const ContextOptions& options);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  VkPhysicalDeviceFeatures enabled_features_{};
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  bool validation_enabled_ = false;
  bool quiet_ = false;
  std::atomic<size_t> validation_messages_{0};
  mutable std::atomic<size_t> checked_messages_{0};  // the count the last checkValidation() saw
};

}  // namespace isd::gpu
