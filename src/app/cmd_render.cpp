// `isd render`: load a scene and an envmap (or the built-in defaults), pick a camera, render one
// frame headless and write linear EXR and/or tonemapped PNG atomically.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/args.h"
#include "app/commands.h"
#include "app/render_inputs.h"
#include "core/error.h"
#include "gpu/context.h"
#include "io/image_write.h"
#include "render/camera_setup.h"
#include "render/renderer.h"

namespace isd::app {
namespace {

constexpr const char* kRenderHelp =
    "usage: isd render [options]\n"
    "  --scene FILE.gltf|FILE.glb   scene (default: the built-in default scene)\n"
    "  --env FILE.exr|FILE.hdr      equirect environment map (default: the built-in sky)\n"
    "  --out FILE.exr               linear HDR output (default: out/render.exr unless --png alone)\n"
    "  --png FILE.png               tonemapped sRGB output (default: out/render.png unless --out alone)\n"
    "  --width N --height N         resolution (default 640x480; at most 16384 and the device limit)\n"
    "  --camera INDEX               use the scene's INDEX-th glTF camera (default: camera 0 if any,\n"
    "                               else one framed from the bounding box)\n"
    "  --eye x,y,z --target x,y,z   explicit pinhole camera (up +Y)\n"
    "  --fov DEG                    vertical field of view (default: the camera's, or 45)\n"
    "  --exposure E                 tonemap exposure for the PNG (default 1)\n"
    "  --method none                shading method (none: plain envmap lookup at the reflected ray)\n"
    "  --mirror all|metallic        all: every surface a mirror tinted by base colour (default);\n"
    "                               metallic: metallic >= 0.5 mirrors, the rest diffuse\n"
    "  --device NAME                pick the Vulkan device whose name contains NAME\n"
    "  --validation                 enable Vulkan validation layers (also ISD_VALIDATION=1)\n";

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runRender(const Words& words) {
  Args args(words,
            {"scene", "env", "out", "png", "width", "height", "camera", "eye", "target", "fov", "exposure",
             "method", "mirror", "device"},
            {"help", "validation"});
  if (args.has("help")) {
    std::fputs(kRenderHelp, stdout);
    return 0;
  }
  const int width = args.getInt("width", 640);
  const int height = args.getInt("height", 480);
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw Error(ExitCode::kUsage, "--width/--height must be in 1..16384 (got " + std::to_string(width) + "x" +
                                      std::to_string(height) + ")");
  const double exposure = args.getDouble("exposure", 1.0);
  if (!(exposure > 0.0)) throw Error(ExitCode::kUsage, "--exposure must be positive");
  const std::string method = args.getString("method", "none");
  if (method != "none") throw Error(ExitCode::kUsage, "--method '" + method + "' is not known (available: none)");
  const std::string mirror = args.getString("mirror", "all");
  if (mirror != "all" && mirror != "metallic")
    throw Error(ExitCode::kUsage, "--mirror must be 'all' or 'metallic' (got '" + mirror + "')");

  std::optional<std::filesystem::path> exr_path, png_path;
  if (auto out = args.get("out")) exr_path = *out;
  if (auto png = args.get("png")) png_path = *png;
  if (!exr_path && !png_path) {
    exr_path = "out/render.exr";
    png_path = "out/render.png";
  }

  auto start = std::chrono::steady_clock::now();
  RenderInputs inputs = loadRenderInputs(args);
  std::printf("scene: %s (%zu triangles), envmap: %s (%dx%d)\n", inputs.scene.source.c_str(),
              inputs.scene.triangleCount(), inputs.envmap_source.c_str(), inputs.envmap.width,
              inputs.envmap.height);
  for (const auto& warning : inputs.scene.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  scene::Camera camera = chooseCamera(args, inputs.scene);
  double load_ms = msSince(start);

  gpu::ContextOptions options;
  options.device_substring = args.getString("device", "");
  options.force_validation = args.has("validation");
  gpu::Context context(options);
  render::checkResolution(context, width, height);

  render::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.mirror_mode = mirror == "all" ? shared::kMirrorAll : shared::kMirrorMetallic;
  settings.irradiance_sh = inputs.irradiance_sh;
  start = std::chrono::steady_clock::now();
  render::Renderer renderer(context, inputs.scene, inputs.envmap, settings);
  double setup_ms = msSince(start);

  render::CameraFrame frame = render::makeCameraFrame(camera, width, height, nearPlaneFor(inputs.scene, camera));
  render::FrameTimings timings;
  ImageRGB image = renderer.render(frame, &timings);

  if (exr_path) io::writeExr(*exr_path, image);
  if (png_path) io::writePng(*png_path, image, static_cast<float>(exposure));
  std::printf("rendered %dx%d, method %s: load %.1f ms, GPU setup %.1f ms, G-buffer %.1f ms, shading %.1f ms\n",
              width, height, method.c_str(), load_ms, setup_ms, timings.gbuffer_ms, timings.shade_ms);
  if (exr_path) std::printf("wrote %s\n", exr_path->string().c_str());
  if (png_path) std::printf("wrote %s\n", png_path->string().c_str());
  return 0;
}

}  // namespace isd::app
