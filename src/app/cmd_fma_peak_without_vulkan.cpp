// Built when ISD_WITH_VULKAN=OFF: the CPU's FMA peak is measured, the shader's cannot be.
#include "app/commands.h"
#include "core/error.h"

namespace isd::app {

void printShaderFmaPeak(const std::string&, int) {
  throw Error(ExitCode::kNoDevice, "this isd was built with ISD_WITH_VULKAN=OFF; `isd fma-peak --vulkan` needs Vulkan");
}

}  // namespace isd::app
