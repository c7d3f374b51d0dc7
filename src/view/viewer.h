// The viewer's frame loop: input -> (re)render with the existing Renderer (offscreen, read back)
// -> split composite -> tonemap + overlays -> copy into the swapchain image -> present. On this
// project's CPU device a frame is CPU-bound anyway, so the frame is composed on the host and the
// swapchain is only a copy target; nothing is rendered again while nothing changes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/precompute.h"
#include "app/render_inputs.h"
#include "scene/scene.h"
#include "view/view_state.h"

namespace isd::view {

struct ViewerOptions {
  int width = 640, height = 480;  // initial window size
  ViewState state;
  scene::Camera camera;
  app::PrecomputeOptions choices;  // window, ISD variant, adaptive (L comes from state.lmax)
  int mirror_mode = 0;
  std::string device_substring;
  bool force_validation = false;
  int screenshot_after = 0;  // > 0: draw that many frames, save the screenshot, exit
  std::filesystem::path exr_path = "out/view.exr";
  std::filesystem::path png_path = "out/view.png";
  std::optional<std::filesystem::path> window_png_path;  // what the window shows, overlays included
  std::optional<std::pair<int, int>> magnifier_pin;      // magnifier at a fixed pixel, not the cursor
};

// Runs until the window closes (exit 0), or after options.screenshot_after frames.
int runViewer(const ViewerOptions& options, const scene::Scene& scene, std::vector<app::EnvmapInput> envmaps);

}  // namespace isd::view
