#include "gpu/context.h"
#include "gpu/memory_budget.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "gpu/vk_check.h"

namespace isd::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kLavapipeHint =
    "no Vulkan device found. On Debian, `apt-get install mesa-vulkan-drivers` provides lavapipe "
    "(a CPU Vulkan driver); on a GPU machine install its vendor's Vulkan driver";

bool envFlag(const char* name) {
  const char* value = std::getenv(name);
  return value && *value && std::strcmp(value, "0") != 0;
}

bool layerAvailable(const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  for (const auto& layer : layers)
    if (std::strcmp(layer.layerName, name) == 0) return true;
  return false;
}

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user) {
  static_cast<Context*>(user)->reportValidationMessage(data->pMessage);
  return VK_FALSE;
}

bool supportsExtensions(VkPhysicalDevice device, const std::vector<std::string>& names) {
  if (names.empty()) return true;
  uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> available(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, available.data()));
  for (const std::string& name : names) {
    bool found = false;
    for (const auto& extension : available) found = found || name == extension.extensionName;
    if (!found) return false;
  }
  return true;
}

// The first queue family with graphics and compute (and presentation, when asked for).
std::optional<uint32_t> findQueueFamily(VkPhysicalDevice device, VkInstance instance,
                                        const std::function<bool(VkInstance, VkPhysicalDevice, uint32_t)>& can_present) {
  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, families.data());
  const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < family_count; ++i)
    if ((families[i].queueFlags & needed) == needed && (!can_present || can_present(instance, device, i))) return i;
  return std::nullopt;
}

int deviceTypeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

}  // namespace

Context::Context(const ContextOptions& options) : quiet_(options.quiet) {
#ifdef NDEBUG
  // Fatal validation implies validation: a single variable is what ctest's gtest discovery can pass.
  bool want_validation =
      options.force_validation || envFlag("ISD_VALIDATION") || envFlag("ISD_VALIDATION_FATAL");
#else
  bool want_validation = true;
#endif
  createInstance(want_validation, options.instance_extensions);
  pickPhysicalDevice(options);
  createDevice(options);
}

Context::~Context() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    if (command_pool_) vkDestroyCommandPool(device_, command_pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  // Messages no checkValidation() saw (from resource destruction, or objects still alive at
  // vkDestroyDevice) would otherwise pass unnoticed; a destructor cannot throw, so with
  // ISD_VALIDATION_FATAL the process ends with the validation exit code instead.
  const size_t unchecked = validation_messages_.load() - checked_messages_.load();
  if (unchecked > 0 && envFlag("ISD_VALIDATION_FATAL")) {
    std::fprintf(stderr, "isd: %zu Vulkan validation message(s) after the last check (teardown)\n", unchecked);
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(static_cast<int>(ExitCode::kValidation));
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

void Context::createInstance(bool want_validation, const std::vector<std::string>& extra_extensions) {
  if (want_validation && !layerAvailable(kValidationLayer)) {
    if (envFlag("ISD_VALIDATION_FATAL"))
      throw Error(ExitCode::kValidation, std::string("validation was requested but ") + kValidationLayer +
                                             " is not installed (Debian: vulkan-validationlayers)");
    std::fprintf(stderr, "warning: %s not installed; running without validation\n", kValidationLayer);
    want_validation = false;
  }
  validation_enabled_ = want_validation;

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "isd";
  app.apiVersion = VK_API_VERSION_1_2;

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = onValidationMessage;
  messenger_info.pUserData = this;
  VkValidationFeatureEnableEXT sync_validation = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &sync_validation;
  features.pNext = &messenger_info;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  if (validation_enabled_) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    info.pNext = &features;
  }
  for (const std::string& name : extra_extensions) extensions.push_back(name.c_str());
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();

  VkResult result = vkCreateInstance(&info, nullptr, &instance_);
  if (result == VK_ERROR_EXTENSION_NOT_PRESENT)
    throw Error(ExitCode::kNoDevice, "the Vulkan instance lacks a window-system extension the window needs");
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
    throw Error(ExitCode::kNoDevice, std::string(kLavapipeHint) + " (vkCreateInstance: " + vkResultName(result) + ")");
  VK_CHECK(result);

  if (validation_enabled_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw Error(ExitCode::kVulkan, "vkCreateDebugUtilsMessengerEXT is not available");
    VK_CHECK(create(instance_, &messenger_info, nullptr, &messenger_));
  }
}

void Context::pickPhysicalDevice(const ContextOptions& options) {
  const std::string& substring = options.device_substring;
  uint32_t count = 0;
  VkResult result = vkEnumeratePhysicalDevices(instance_, &count, nullptr);
  if (result == VK_ERROR_INITIALIZATION_FAILED || count == 0) throw Error(ExitCode::kNoDevice, kLavapipeHint);
  VK_CHECK(result);
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));

  std::string names;
  int best_rank = 1 << 30;
  for (VkPhysicalDevice device : devices) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    names += std::string(names.empty() ? "" : ", ") + props.deviceName;
    if (!substring.empty() && std::string(props.deviceName).find(substring) == std::string::npos) continue;
    if (VK_API_VERSION_MINOR(props.apiVersion) < 2 && VK_API_VERSION_MAJOR(props.apiVersion) == 1) continue;
    if (!supportsExtensions(device, options.device_extensions)) continue;
    if (options.can_present && !findQueueFamily(device, instance_, options.can_present)) continue;
    int rank = deviceTypeRank(props.deviceType);
    if (rank < best_rank) {
      best_rank = rank;
      physical_device_ = device;
      properties_ = props;
    }
  }
  if (!physical_device_) {
    if (!substring.empty())
      throw Error(ExitCode::kNoDevice, "no Vulkan 1.2 device matches --device '" + substring + "'" +
                                           (options.can_present ? " and can present to the window" : "") +
                                           " (found: " + names + ")");
    if (options.can_present)
      throw Error(ExitCode::kNoDevice, "no Vulkan 1.2 device can present to the window (found: " + names + ")");
    throw Error(ExitCode::kNoDevice, std::string(kLavapipeHint) + " (no Vulkan 1.2 device among: " + names + ")");
  }
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);
  if (!quiet_) std::printf("Vulkan device: %s\n", properties_.deviceName);
  if (isCpuDevice())
    std::fprintf(stderr, "warning: '%s' is a CPU device: timings measure the CPU rasterizer, not a GPU\n",
                 properties_.deviceName);
}

void Context::createDevice(const ContextOptions& options) {
  std::optional<uint32_t> family = findQueueFamily(physical_device_, instance_, options.can_present);
  if (!family) throw Error(ExitCode::kNoDevice, deviceName() + " has no graphics+compute queue");
  queue_family_ = *family;

  VkPhysicalDeviceFeatures supported;
  vkGetPhysicalDeviceFeatures(physical_device_, &supported);
  enabled_features_.samplerAnisotropy = supported.samplerAnisotropy;

  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  info.pEnabledFeatures = &enabled_features_;
  std::vector<const char*> extensions;
  for (const std::string& name : options.device_extensions) extensions.push_back(name.c_str());
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VK_CHECK(vkCreateDevice(physical_device_, &info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  VK_CHECK(vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_));
}

uint32_t Context::findMemoryType(uint32_t type_bits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags preferred) const {
  uint32_t fallback = UINT32_MAX;
  for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
    if (!(type_bits & (1u << i))) continue;
    VkMemoryPropertyFlags flags = memory_properties_.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (fallback == UINT32_MAX) fallback = i;
  }
  return fallback;
}

DeviceHandle<VkDeviceMemory> Context::allocateMemory(const VkMemoryRequirements& requirements,
                                                     VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                                     const char* what) const {
  uint32_t type = findMemoryType(requirements.memoryTypeBits, required, preferred);
  if (type == UINT32_MAX) throw Error(ExitCode::kDeviceLimit, std::string("no suitable memory type for ") + what);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = requirements.size;
  alloc.memoryTypeIndex = type;
  checkDeviceMemoryFits(*this, requirements.size, what);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  const VkResult result = vkAllocateMemory(device_, &alloc, nullptr, &memory);
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw Error(ExitCode::kDeviceLimit, std::string("the device is out of memory allocating ") +
                                            formatMiB(requirements.size) + " for " + what);
  VK_CHECK(result);
  recordDeviceAllocation(memory, requirements.size);
  return DeviceHandle<VkDeviceMemory>(device_, memory, trackedFreeMemory);
}

double Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = command_pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
  struct FreeOnExit {
    VkDevice device;
    VkCommandPool pool;
    VkCommandBuffer cmd;
    ~FreeOnExit() { vkFreeCommandBuffers(device, pool, 1, &cmd); }
  } free_on_exit{device_, command_pool_, cmd};

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));

  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence_raw = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence_raw));
  DeviceHandle<VkFence> fence(device_, fence_raw, vkDestroyFence);

  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  auto start = std::chrono::steady_clock::now();
  VK_CHECK(vkQueueSubmit(queue_, 1, &submit, fence.get()));
  // A bounded wait: a hung device is reported, never waited on forever.
  constexpr uint64_t kTimeoutNs = 600ull * 1000 * 1000 * 1000;
  VkResult wait = vkWaitForFences(device_, 1, &fence_raw, VK_TRUE, kTimeoutNs);
  if (wait == VK_TIMEOUT) throw Error(ExitCode::kVulkan, "GPU work did not finish within 600 s");
  VK_CHECK(wait);
  auto end = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(end - start).count();
}

void Context::reportValidationMessage(const char* message) {
  validation_messages_.fetch_add(1);
  std::fprintf(stderr, "vulkan validation: %s\n", message);
}

void Context::checkValidation(const char* stage) const {
  size_t count = validation_messages_.load();
  checked_messages_.store(count);
  if (count > 0 && envFlag("ISD_VALIDATION_FATAL"))
    throw Error(ExitCode::kValidation, std::to_string(count) + " Vulkan validation message(s) during " + stage);
}

}  // namespace isd::gpu
