// Built when ISD_WITH_VIEWER is off (no GLFW, or no Vulkan): `isd view` says why it cannot run.
#include "app/commands.h"
#include "core/error.h"

namespace isd::app {

int runView(const Words&) {
  throw Error(ExitCode::kNoDevice,
              "this isd was built without the viewer (ISD_WITH_VIEWER=OFF: it needs Vulkan and GLFW, "
              "Debian libglfw3-dev); `isd render` renders headless");
}

}  // namespace isd::app
