// The one checked-result path for Vulkan calls: every call goes through VK_CHECK, which is always
// on (release builds too) and throws isd::Error naming the expression, the file:line and the
// VkResult. Out-of-memory results map to kDeviceLimit so the user reads them as "too big".
#pragma once

#include <vulkan/vulkan.h>

namespace isd::gpu {

const char* vkResultName(VkResult result);
void checkVk(VkResult result, const char* expression, const char* file, int line);

}  // namespace isd::gpu

#define VK_CHECK(expr) ::isd::gpu::checkVk((expr), #expr, __FILE__, __LINE__)
