#include "gpu/vk_check.h"

#include <string>

#include "core/error.h"

namespace isd::gpu {

const char* vkResultName(VkResult result) {
  switch (result) {
#define ISD_CASE(name) \
  case name:           \
    return #name;
    ISD_CASE(VK_SUCCESS)
    ISD_CASE(VK_NOT_READY)
    ISD_CASE(VK_TIMEOUT)
    ISD_CASE(VK_INCOMPLETE)
    ISD_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    ISD_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    ISD_CASE(VK_ERROR_INITIALIZATION_FAILED)
    ISD_CASE(VK_ERROR_DEVICE_LOST)
    ISD_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    ISD_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    ISD_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    ISD_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    ISD_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    ISD_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    ISD_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    ISD_CASE(VK_ERROR_FRAGMENTED_POOL)
    ISD_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    ISD_CASE(VK_ERROR_UNKNOWN)
#undef ISD_CASE
    default:
      return "VkResult(unnamed)";
  }
}

void checkVk(VkResult result, const char* expression, const char* file, int line) {
  if (result == VK_SUCCESS) return;
  std::string message = std::string(expression) + " returned " + vkResultName(result) + " at " + file + ":" +
                        std::to_string(line);
  bool out_of_memory = result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY;
  throw Error(out_of_memory ? ExitCode::kDeviceLimit : ExitCode::kVulkan, message);
}

}  // namespace isd::gpu
