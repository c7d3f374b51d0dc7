#include "view/glfw_window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdlib>

#include "core/error.h"
#include "gpu/vk_check.h"

namespace isd::view {
namespace {

// GLFW reports failures through a callback; the last message goes into the isd::Error we throw.
std::string& lastGlfwError() {
  static std::string message;
  return message;
}

void onGlfwError(int, const char* description) { lastGlfwError() = description ? description : "unknown"; }

GlfwWindow& owner(GLFWwindow* window) { return *static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window)); }

// Window coordinates -> framebuffer pixels (they differ on high-DPI displays).
void toFramebuffer(GLFWwindow* window, double& x, double& y) {
  int window_w = 0, window_h = 0, fb_w = 0, fb_h = 0;
  glfwGetWindowSize(window, &window_w, &window_h);
  glfwGetFramebufferSize(window, &fb_w, &fb_h);
  if (window_w > 0 && window_h > 0) {
    x *= static_cast<double>(fb_w) / window_w;
    y *= static_cast<double>(fb_h) / window_h;
  }
}

void onKey(GLFWwindow* window, int key, int, int action, int mods) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) owner(window).pending().keys.push_back({key, mods});
}

void onCursor(GLFWwindow* window, double x, double y) {
  toFramebuffer(window, x, y);
  GlfwWindow& self = owner(window);
  InputEvents& events = self.pending();
  const bool dragging = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS ||
                        glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                        glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  if (dragging && self.last_x_ >= 0) {
    events.drag_dx += x - self.last_x_;
    events.drag_dy += y - self.last_y_;
  }
  self.last_x_ = x;
  self.last_y_ = y;
  self.cursor_inside_ = true;  // motion arrives while the cursor is over the window (or dragging)
}

void onCursorEnter(GLFWwindow* window, int entered) { owner(window).cursor_inside_ = entered == GLFW_TRUE; }

void onButton(GLFWwindow* window, int button, int action, int) {
  if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS) owner(window).pending().left_pressed = true;
}

void onScroll(GLFWwindow* window, double, double y) { owner(window).pending().scroll += y; }

void onResize(GLFWwindow* window, int, int) { owner(window).pending().resized = true; }

}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title) {
  glfwSetErrorCallback(onGlfwError);
  requireDisplay();
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if (!glfwInit())
    throw Error(ExitCode::kNoDevice, "cannot open the display '" + std::string(display && *display ? display : wayland) +
                                         "' for the viewer window: " + lastGlfwError() +
                                         " (headless machines: `xvfb-run -a isd view ...` or `isd render`)");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw Error(ExitCode::kNoDevice, "GLFW finds no Vulkan loader for windows: " + lastGlfwError() +
                                         " (Debian: libvulkan1 and mesa-vulkan-drivers)");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error(ExitCode::kNoDevice, "cannot create the viewer window: " + lastGlfwError());
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, onKey);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetMouseButtonCallback(window_, onButton);
  glfwSetCursorEnterCallback(window_, onCursorEnter);
  glfwSetScrollCallback(window_, onScroll);
  glfwSetFramebufferSizeCallback(window_, onResize);
}

void GlfwWindow::requireDisplay() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw Error(ExitCode::kNoDevice,
                "no display: `isd view` opens a window, but neither DISPLAY nor WAYLAND_DISPLAY is set. "
                "Run it in a desktop session, under a virtual display (`xvfb-run -a isd view ...`), or "
                "render headless with `isd render`");
}

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> GlfwWindow::requiredInstanceExtensions() {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw Error(ExitCode::kNoDevice, "no Vulkan surface extensions for this window system: " + lastGlfwError());
  return std::vector<std::string>(names, names + count);
}

bool GlfwWindow::canPresent(VkInstance instance, VkPhysicalDevice device, uint32_t queue_family) {
  return glfwGetPhysicalDevicePresentationSupport(instance, device, queue_family) == GLFW_TRUE;
}

VkSurfaceKHR GlfwWindow::createSurface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
  return surface;
}

void GlfwWindow::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(window_); }

void GlfwWindow::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

InputEvents GlfwWindow::pollInput(double wait_seconds) {
  if (wait_seconds > 0)
    glfwWaitEventsTimeout(wait_seconds);
  else
    glfwPollEvents();
  InputEvents events = std::move(pending_);
  pending_ = InputEvents{};
  events.left_down = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  events.right_down = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  events.middle_down = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  events.shift_held = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                      glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  if (cursor_inside_) {
    events.cursor_x = last_x_;
    events.cursor_y = last_y_;
  }
  return events;
}

}  // namespace isd::view
