// Built when ISD_WITH_VULKAN=OFF: the math-core commands work, rendering says why it cannot.
#include "app/commands.h"
#include "core/error.h"

namespace isd::app {

int runRender(const Words&) {
  throw Error(ExitCode::kNoDevice,
              "this isd was built with ISD_WITH_VULKAN=OFF; reconfigure with -DISD_WITH_VULKAN=ON to render");
}

}  // namespace isd::app
