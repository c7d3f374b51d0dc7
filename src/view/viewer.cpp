#include "view/viewer.h"

#include <chrono>
#include <cstdio>

#include "core/error.h"
#include "io/image_write.h"
#include "view/frame_stats.h"
#include "view/frame_upload.h"
#include "view/glfw_window.h"
#include "view/orbit_camera.h"
#include "view/split_view.h"
#include "view/swapchain.h"
#include "view/view_controls.h"
#include "view/view_renderer.h"

namespace isd::view {
namespace {

// How long an idle viewer sleeps in the event wait before looking again (no busy loop).
constexpr double kIdleWaitSeconds = 0.25;

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

gpu::ContextOptions presentingContextOptions(const ViewerOptions& options) {
  gpu::ContextOptions context_options;
  context_options.device_substring = options.device_substring;
  context_options.force_validation = options.force_validation;
  context_options.instance_extensions = GlfwWindow::requiredInstanceExtensions();
  context_options.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  context_options.can_present = GlfwWindow::canPresent;
  return context_options;
}

// The last rendered frame: both halves stay so that dragging the divider only re-composes.
struct RenderedFrame {
  ImageRGB left, right;
  render::FrameTimings left_timings, right_timings;
  ImageRGB composite;  // linear: what a screenshot writes
};

std::string titleText(const ViewState& state, const RenderedFrame& frame, const std::string& envmap, int width,
                      int height, double display_ms) {
  std::string title = "isd view  " + methodLabel(state.left, state.ssaa) + " " + describeTimings(frame.left_timings);
  if (state.split)
    title += "  |  " + methodLabel(state.right, state.ssaa) + " " + describeTimings(frame.right_timings);
  char tail[160];
  std::snprintf(tail, sizeof tail, "  |  L %d, footprint %dx, exposure %.2f, %s, %dx%d, display %.0f ms", state.lmax,
                state.footprint_scale, state.exposure,
                envmap.c_str(), width, height, display_ms);
  return title + tail;
}

void saveScreenshot(const ViewerOptions& options, const RenderedFrame& frame, const std::vector<uint8_t>& shown,
                    const scene::Camera& camera, float exposure) {
  io::writeExr(options.exr_path, frame.composite);
  io::writePng(options.png_path, frame.composite, exposure);
  std::printf("screenshot: wrote %s and %s\n", options.exr_path.string().c_str(), options.png_path.string().c_str());
  if (options.window_png_path) {
    io::writePngSrgb8(*options.window_png_path, frame.composite.width, frame.composite.height, shown);
    std::printf("screenshot: wrote %s (the window, overlays included)\n", options.window_png_path->string().c_str());
  }
  // The same view headless: `isd render` with these flags renders this camera.
  std::printf("camera: --eye %.9g,%.9g,%.9g --target %.9g,%.9g,%.9g --fov %.9g\n", camera.eye.x, camera.eye.y,
              camera.eye.z, camera.target.x, camera.target.y, camera.target.z, camera.yfov_degrees);
}

}  // namespace

int runViewer(const ViewerOptions& options, const scene::Scene& scene, std::vector<app::EnvmapInput> envmaps) {
  // Line-buffered even into a pipe or file: the log of a long interactive session follows it live.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  GlfwWindow window(options.width, options.height, "isd view");
  gpu::Context context(presentingContextOptions(options));
  Swapchain swapchain(context, window.createSurface(context.instance()));
  FrameUpload upload(context);
  ViewRenderer renderer(context, scene, std::move(envmaps), options.choices, options.mirror_mode);
  ViewControls controls(renderer.envmapCount());
  OrbitCamera camera(options.camera);
  ViewState state = options.state;
  FrameStats stats;
  RenderedFrame frame;
  std::vector<uint8_t> shown;
  if (options.screenshot_after == 0) std::fputs(kViewKeysHelp, stdout);

  bool need_swapchain = true, need_render = true, need_display = true;
  int frames_drawn = 0;
  while (!window.shouldClose()) {
    const bool busy = need_render || need_display || need_swapchain || options.screenshot_after > 0;
    const InputEvents events = window.pollInput(busy ? 0.0 : kIdleWaitSeconds);
    const VkExtent2D extent = swapchain.extent();
    const ControlResult control = controls.apply(events, static_cast<int>(extent.width), static_cast<int>(extent.height), state, camera);
    if (control.quit) break;
    need_render |= control.render;
    need_display |= control.display;
    need_swapchain |= events.resized;

    if (need_swapchain) {
      int width = 0, height = 0;
      window.framebufferSize(width, height);
      const VkExtent2D before = swapchain.extent();
      if (!swapchain.recreate(width, height)) {  // minimised: nothing to draw until it has an area
        window.pollInput(kIdleWaitSeconds);
        continue;
      }
      need_swapchain = false;
      // A new size needs a new render; a suboptimal or lost swapchain of the same size only a new display.
      const VkExtent2D after = swapchain.extent();
      if (after.width != before.width || after.height != before.height) need_render = true;
      need_display = true;
    }
    const int width = static_cast<int>(swapchain.extent().width);
    const int height = static_cast<int>(swapchain.extent().height);

    // In --screenshot-after mode every frame is rendered, so N frames means N renders.
    if (need_render || options.screenshot_after > 0) {
      const double rebuild_ms = renderer.ensure({width, height, state.lmax, state.envmap, state.exposure, state.footprint_scale});
      if (rebuild_ms > 0) std::printf("renderer (re)built for %dx%d, L %d in %.0f ms\n", width, height, state.lmax, rebuild_ms);
      frame.left = renderer.render(camera.camera(), state.left, state.ssaa, &frame.left_timings);
      stats.add(methodLabel(state.left, state.ssaa), frame.left_timings.frame_ms);
      if (state.split) {
        frame.right = renderer.render(camera.camera(), state.right, state.ssaa, &frame.right_timings);
        stats.add(methodLabel(state.right, state.ssaa), frame.right_timings.frame_ms);
      }
      need_render = false;
      need_display = true;
    }
    if (need_display) {
      const auto display_start = std::chrono::steady_clock::now();
      frame.composite = state.split ? composeSplit(frame.left, frame.right, state.dividerColumn(width)) : frame.left;
      Overlays overlays;
      if (state.split) overlays.divider_x = state.dividerColumn(width);
      if (options.magnifier_pin) {
        overlays.magnifier_x = options.magnifier_pin->first;
        overlays.magnifier_y = options.magnifier_pin->second;
      } else if (state.magnifier) {
        overlays.magnifier_x = static_cast<int>(events.cursor_x);
        overlays.magnifier_y = static_cast<int>(events.cursor_y);
      }
      shown = displayBytes(frame.composite, state.exposure, overlays);
      const std::optional<uint32_t> image = swapchain.acquire();
      if (!image) {  // out of date (resized between the size query and now): recreate, draw again
        need_swapchain = true;
        continue;
      }
      upload.copyToImage(swapchain.image(*image), swapchain.extent().width, swapchain.extent().height, shown, swapchain.bgra());
      if (!swapchain.present(*image)) need_swapchain = true;
      context.checkValidation("presenting");
      need_display = false;
      ++frames_drawn;
      const double display_ms = msSince(display_start);
      stats.add("(display)", display_ms);  // compose, tonemap, overlays, copy, present
      window.setTitle(titleText(state, frame, renderer.envmapSource(state.envmap), width, height, display_ms));
    }
    if (control.screenshot) saveScreenshot(options, frame, shown, camera.camera(), state.exposure);
    if (options.screenshot_after > 0 && frames_drawn >= options.screenshot_after) {
      saveScreenshot(options, frame, shown, camera.camera(), state.exposure);
      break;
    }
  }
  std::printf("viewer: %d frame(s) drawn; frame times per method (GPU work) and of the display:\n%s", frames_drawn,
              stats.summary().c_str());
  return 0;
}

}  // namespace isd::view
