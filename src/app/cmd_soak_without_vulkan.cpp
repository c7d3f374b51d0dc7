// Built when ISD_WITH_VULKAN=OFF: the soak renders, so it says why it cannot run.
#include "app/commands.h"
#include "core/error.h"

namespace isd::app {

int runSoak(const Words&) {
  throw Error(ExitCode::kNoDevice, "this isd was built with ISD_WITH_VULKAN=OFF; `isd soak` needs the renderer");
}

}  // namespace isd::app
