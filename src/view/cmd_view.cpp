// `isd view`: the flags of the interactive viewer, checked and turned into ViewerOptions. The
// scene, envmap and camera flags are `isd render`'s, read by the same functions, so a viewer
// started with a render's flags shows that render.
#include <cstdio>
#include <sstream>

#include "app/args.h"
#include "app/commands.h"
#include "app/render_inputs.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "render/isd_table.h"
#include "view/glfw_window.h"
#include "view/view_controls.h"
#include "view/viewer.h"

namespace isd::app {
namespace {

constexpr const char* kViewHelp =
    "usage: isd view [options]    (a window; needs a display, e.g. `xvfb-run -a isd view` on a headless machine)\n"
    "  --scene FILE.gltf|FILE.glb   scene (default: the built-in default scene)\n"
    "  --env FILE[,FILE...]         equirect envmaps to cycle through with E (default: the built-in sky)\n"
    "  --width N --height N         initial window size (default 640x480)\n"
    "  --camera INDEX | --eye x,y,z --target x,y,z, --fov DEG, --orbit DEG   start camera, as isd render\n"
    "  --method none|fxaa|cubemap|isd|ssaa   method shown (the left half in split mode; default isd)\n"
    "  --compare METHOD             split screen: METHOD on the right half (default none with --split)\n"
    "  --split                      start in split-screen mode   --divider F   its position (0..1, default 0.5)\n"
    "  --ssaa N (default 4)  --lmax L (default 15)  --exposure E (default 1)  --window hann|lanczos|none\n"
    "  --isd-variant auto|generated|generic  --mirror all|metallic  --device NAME  --validation   as isd render\n"
    "  --magnifier x,y              pin the magnifier at pixel (x, y) instead of the cursor\n"
    "  --screenshot-after N         draw N frames, write the screenshot, exit 0 (for tests)\n"
    "  --out FILE.exr --png FILE.png   screenshot files (default out/view.exr, out/view.png), the same\n"
    "                               linear EXR and tonemapped PNG as isd render (no overlays)\n"
    "  --window-png FILE.png        also save what the window shows (divider and magnifier drawn)\n";

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream stream(list);
  for (std::string item; std::getline(stream, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

view::ViewState parseState(const Args& args) {
  view::ViewState state;
  state.left = view::parseViewMethod(args.getString("method", "isd"));
  state.split = args.has("split") || args.has("compare");
  state.right = view::parseViewMethod(args.getString("compare", "none"));
  state.divider = args.getDouble("divider", 0.5);
  if (!(state.divider >= 0.0 && state.divider <= 1.0)) throw Error(ExitCode::kUsage, "--divider must be in 0..1");
  state.ssaa = args.getInt("ssaa", 4);
  if (state.ssaa < 1 || state.ssaa > render::kMaxSsaa)
    throw Error(ExitCode::kUsage, "--ssaa must be in 1.." + std::to_string(render::kMaxSsaa));
  state.lmax = args.getInt("lmax", 15);
  if (state.lmax < 1 || state.lmax > render::kMaxIsdDegree)
    throw Error(ExitCode::kUsage, "--lmax must be in 1.." + std::to_string(render::kMaxIsdDegree));
  state.exposure = static_cast<float>(args.getDouble("exposure", 1.0));
  if (!(state.exposure > 0.0f)) throw Error(ExitCode::kUsage, "--exposure must be positive");
  return state;
}

}  // namespace

int runView(const Words& words) {
  Args args(words,
            {"scene", "env", "width", "height", "camera", "eye", "target", "fov", "orbit", "method", "compare",
             "divider", "ssaa", "lmax", "exposure", "window", "isd-variant", "mirror", "device", "magnifier",
             "screenshot-after", "out", "png", "window-png"},
            {"help", "split", "validation"});
  if (args.has("help")) {
    std::fputs(kViewHelp, stdout);
    std::fputs(view::kViewKeysHelp, stdout);
    return 0;
  }
  view::ViewerOptions options;
  options.width = args.getInt("width", 640);
  options.height = args.getInt("height", 480);
  if (options.width <= 0 || options.height <= 0 || options.width > 16384 || options.height > 16384)
    throw Error(ExitCode::kUsage, "--width/--height must be in 1..16384");
  options.state = parseState(args);
  options.choices.window = sh::parseWindow(args.getString("window", "hann"));
  const std::string variant = args.getString("isd-variant", "auto");
  if (variant != "auto" && variant != "generated" && variant != "generic")
    throw Error(ExitCode::kUsage, "--isd-variant must be 'auto', 'generated' or 'generic'");
  options.choices.variant = variant;  // auto: generated up to L = 30, generic above
  const std::string mirror = args.getString("mirror", "all");
  if (mirror != "all" && mirror != "metallic")
    throw Error(ExitCode::kUsage, "--mirror must be 'all' or 'metallic' (got '" + mirror + "')");
  options.mirror_mode = mirror == "all" ? shared::kMirrorAll : shared::kMirrorMetallic;
  options.device_substring = args.getString("device", "");
  options.force_validation = args.has("validation");
  options.screenshot_after = args.getInt("screenshot-after", 0);
  if (options.screenshot_after < 0 || options.screenshot_after > 100000)
    throw Error(ExitCode::kUsage, "--screenshot-after must be in 0..100000");
  if (auto out = args.get("out")) options.exr_path = *out;
  if (auto png = args.get("png")) options.png_path = *png;
  if (auto window_png = args.get("window-png")) options.window_png_path = *window_png;
  for (const char* flag : {"out", "png", "window-png"})  // the screenshots' own defaults are checked when taken
    if (auto path = args.get(flag)) io::checkWritable(*path);
  if (auto pin = args.get("magnifier")) {
    const std::vector<std::string> xy = splitList(*pin);
    if (xy.size() != 2) throw Error(ExitCode::kUsage, "--magnifier takes x,y (pixels)");
    try {
      options.magnifier_pin = {std::stoi(xy[0]), std::stoi(xy[1])};
    } catch (const std::exception&) {
      throw Error(ExitCode::kUsage, "--magnifier takes x,y (pixels), got '" + *pin + "'");
    }
  }

  view::GlfwWindow::requireDisplay();
  const scene::Scene scene = loadSceneInput(args.get("scene"));
  for (const auto& warning : scene.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  std::vector<EnvmapInput> envmaps;
  if (auto list = args.get("env"))
    for (const std::string& path : splitList(*list)) envmaps.push_back(loadEnvmapInput(path));
  if (envmaps.empty()) envmaps.push_back(loadEnvmapInput(std::nullopt));
  options.camera = chooseCamera(args, scene);
  std::printf("scene: %s (%zu triangles), %zu envmap(s)\n", scene.source.c_str(), scene.triangleCount(), envmaps.size());
  return view::runViewer(options, scene, std::move(envmaps));
}

}  // namespace isd::app
