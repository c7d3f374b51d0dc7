// The GLFW side of the viewer: library start-up, one window with no client API (Vulkan draws into
// it), and the input of each frame gathered from GLFW's callbacks into plain data, so the rest of
// the viewer never sees GLFW. Without a display it throws isd::Error(kNoDevice) with a message
// that says what to do, rather than crashing or hanging.
#pragma once

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace isd::view {

struct KeyPress {
  int key;   // GLFW_KEY_*
  int mods;  // GLFW_MOD_*
};

// What happened since the last pollInput(); cursor positions are in framebuffer pixels.
struct InputEvents {
  std::vector<KeyPress> keys;
  double cursor_x = -1, cursor_y = -1;   // current position (-1: outside the window)
  double drag_dx = 0, drag_dy = 0;       // cursor motion while a button was held
  double scroll = 0;                     // wheel steps (positive: away from the user)
  bool left_down = false, right_down = false, middle_down = false;
  bool shift_held = false;
  bool left_pressed = false;             // went down in this batch (starts a drag)
  bool resized = false;
};

class GlfwWindow {
 public:
  GlfwWindow(int width, int height, const std::string& title);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  // Throws isd::Error(kNoDevice) with what to do when no display is set: checked before any slow
  // loading, so a headless run fails at once.
  static void requireDisplay();
  // The instance extensions GLFW needs for a surface on this window system.
  static std::vector<std::string> requiredInstanceExtensions();
  static bool canPresent(VkInstance instance, VkPhysicalDevice device, uint32_t queue_family);

  VkSurfaceKHR createSurface(VkInstance instance) const;
  void framebufferSize(int& width, int& height) const;
  bool shouldClose() const;
  void requestClose();
  void setTitle(const std::string& title);
  // Returns the input gathered since the last call; waits up to `wait_seconds` for an event when
  // nothing needs drawing (0: just poll), so an idle viewer does not spin a CPU core.
  InputEvents pollInput(double wait_seconds);

  // GLFW callbacks forward here; public only for them.
  InputEvents& pending() { return pending_; }
  double last_x_ = -1, last_y_ = -1;
  bool cursor_inside_ = false;

 private:
  GLFWwindow* window_ = nullptr;
  InputEvents pending_;
};

}  // namespace isd::view
