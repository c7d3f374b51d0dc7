// `isd render`: load a scene and an envmap (or the built-in defaults), pick a camera, render
// headless with one method and write linear EXR and/or tonemapped PNG atomically.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/args.h"
#include "render/band_limited_env.h"
#include "app/commands.h"
#include "render/isd_shader_source.h"
#include "render/isd_table.h"
#include "render/adaptive_isd.h"
#include "app/precompute.h"
#include "app/render_inputs.h"
#include "core/error.h"
#include "gpu/context.h"
#include "io/atomic_file.h"
#include "io/image_write.h"
#include "render/camera_setup.h"
#include "render/envmap_sampling.h"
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
    "  --orbit DEG                  turn the eye by DEG about the vertical axis through the target\n"
    "  --exposure E                 tonemap exposure for the PNG (default 1)\n"
    "  --method none|ssaa|isd       none: one envmap lookup at the reflected ray per pixel;\n"
    "                               ssaa: N x N sub-pixel samples, box filter (see --ssaa);\n"
    "                               isd: the reflection integrated over the pixel's footprint (default);\n"
    "                               cubemap: mip-mapped cube map, textureGrad with the analytic dr, 16x aniso\n"
    "  --ssaa N                     samples per axis for --method ssaa (1..32, default 4; 16 is the reference)\n"
    "  --method fxaa|isd+fxaa|ssaa+fxaa  FXAA 3.11 (quality path) after the tonemap, alone or after a method\n"
    "  --fxaa-preset 12|39          FXAA preset (default 12; 39 is extreme quality)\n"
    "  --env-mode sh|full           sh: every method sees the windowed band-limited E_L (default);\n"
    "                               full: the original envmap, bilinear; for isd the hybrid: ISD on E_L plus\n"
    "                               the residual E - E_L integrated over the same footprint (the pixel box\n"
    "                               through the reflection Jacobian, stratified taps of its mip-mapped equirect)\n"
    "  --lmax L|auto                SH degree of E_L (1..40, default 15); auto: the smallest L (<= 30)\n"
    "                               dropping at most --lmax-tolerance of the tonemapped envmap's energy (default 0.05)\n"
    "  --window hann|lanczos|none   window applied to the SH coefficients (default hann)\n"
    "  --isd-variant auto|generated|generic  generated: constants baked into a run-time compiled\n"
    "                               shader (fast on lavapipe, L <= 30); generic: loops over buffers;\n"
    "                               auto (default): generated up to L = 30, generic above\n"
    "  --isd-directions pairs|general  (isd) the decomposition's lobes: pairs (default), the kernel's\n"
    "                               mirror pairs, 2 floor(L/2) + 1 of them; general: 2L+1 (the same\n"
    "                               integral, twice the work; for comparison)\n"
    "  --adaptive on|off|bands      (isd) on (default): each mirror pixel takes the cheapest of delta\n"
    "                               (E_L at r), 5-point cubature, ISD with high bands dropped, full ISD,\n"
    "                               whose estimated error is within --tolerance; bands: delta and\n"
    "                               dropped bands only; off: plain ISD on every mirror pixel\n"
    "  --tolerance E                (isd) adaptive error budget relative to the envmap's mean radiance\n"
    "                               (default 0.01; 0 makes every pixel full ISD)\n"
    "  --footprint 1x|2x            (isd, cubemap) where the per-pixel footprint comes from: 1x, the frame's\n"
    "                               G-buffer (default); 2x, a second G-buffer at twice the resolution,\n"
    "                               four samples per pixel (closer to SSAA's footprint, one more G-buffer pass)\n"
    "  --aov DIR                    (isd) also write the curvature buffer and kernel widths as EXR\n"
    "  --frames N                   render N frames and report the median time (default 1)\n"
    "  --mirror all|metallic        all: every surface a mirror tinted by base colour (default);\n"
    "                               metallic: metallic >= 0.5 mirrors, the rest diffuse\n"
    "  --device NAME                pick the Vulkan device whose name contains NAME\n"
    "  --validation                 enable Vulkan validation layers (also ISD_VALIDATION=1)\n";

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

render::FrameRequest parseMethod(const Args& args) {
  std::string method = args.getString("method", "isd");
  render::FrameRequest request;
  const std::string fxaa_suffix = "+fxaa";
  if (method == "fxaa") {
    method = "none";
    request.fxaa_preset = 12;
  } else if (method.size() > fxaa_suffix.size() && method.ends_with(fxaa_suffix)) {
    method = method.substr(0, method.size() - fxaa_suffix.size());
    request.fxaa_preset = 12;
  }
  if (request.fxaa_preset != 0) {
    request.fxaa_preset = args.getInt("fxaa-preset", 12);
    if (request.fxaa_preset != 12 && request.fxaa_preset != 39)
      throw Error(ExitCode::kUsage, "--fxaa-preset must be 12 or 39");
  } else if (args.has("fxaa-preset")) {
    throw Error(ExitCode::kUsage, "--fxaa-preset goes with --method fxaa or METHOD+fxaa");
  }
  if (method == "none") {
    request.method = render::Method::kNone;
  } else if (method == "isd") {
    request.method = render::Method::kIsd;
  } else if (method == "cubemap") {
    request.method = render::Method::kCubemap;
  } else if (method == "ssaa") {
    request.method = render::Method::kSsaa;
    request.ssaa = args.getInt("ssaa", 4);
    if (request.ssaa < 1 || request.ssaa > render::kMaxSsaa)
      throw Error(ExitCode::kUsage, "--ssaa must be in 1.." + std::to_string(render::kMaxSsaa));
  } else {
    throw Error(ExitCode::kUsage, "--method '" + args.getString("method", "") +
                                      "' is not known (available: none, ssaa, isd, cubemap, fxaa, and METHOD+fxaa)");
  }
  if (args.has("ssaa") && request.method != render::Method::kSsaa)
    throw Error(ExitCode::kUsage, "--ssaa goes with --method ssaa");
  return request;
}

std::string methodName(const render::FrameRequest& request) {
  std::string name = request.method == render::Method::kNone      ? "none"
                     : request.method == render::Method::kSsaa    ? "ssaa"
                     : request.method == render::Method::kCubemap ? "cubemap"
                                                                  : "isd";
  if (request.fxaa_preset != 0) name += "+fxaa" + std::to_string(request.fxaa_preset);
  return name;
}

void writeAovs(const std::filesystem::path& dir, const render::KernelImages& kernel) {
  io::writeExr(dir / "sigmas.exr", kernel.sigmas);
  io::writeExr(dir / "normal_dx.exr", kernel.normal_dx);
  io::writeExr(dir / "normal_dy.exr", kernel.normal_dy);
  io::writeExr(dir / "reflected.exr", kernel.reflected);
  io::writeExr(dir / "kernel_centre.exr", kernel.kernel_centre);
  io::writeExr(dir / "major_axis.exr", kernel.major_axis);
  io::writeExr(dir / "interior_mirror.exr", kernel.interior_mirror);
  io::writePng(dir / "interior_mirror.png", kernel.interior_mirror, 100.0f);  // 1 -> white
  io::writeExr(dir / "interior_same_surface.exr", kernel.interior_same_surface);
  io::writePng(dir / "interior_same_surface.png", kernel.interior_same_surface, 100.0f);
  std::printf("wrote AOVs to %s: sigmas.exr (R sigma_major, G sigma_minor, B anisotropy, radians), "
              "normal_dx.exr, normal_dy.exr, reflected.exr, kernel_centre.exr, major_axis.exr, interior_mirror.exr, "
              "interior_same_surface.exr\n",
              dir.string().c_str());
}

// Issue 5 states the ISD pass's throughput by its own operation count, about 9.3 flops per SH basis
// function per direction (the recurrence, the angular terms and the RGB multiply-add), so the
// figure compares with `isd fma-peak`. Only the table pixels run directions; the delta pixels
// are one evaluation each and are left out.
constexpr double kFlopsPerBasisFunction = 9.3;

void printIsdWork(const render::IsdSetup& isd, const render::FrameTimings& timings) {
  const double pixels = timings.isd_paths.table;
  const double directions = static_cast<double>(isd.table.directions.size());
  const double basis = (isd.table.lmax + 1.0) * (isd.table.lmax + 1.0);
  const double gflop = pixels * directions * basis * kFlopsPerBasisFunction * 1e-9;
  std::printf("ISD work (issue 5's model, %.1f flops per basis function per direction): %.0f pixels x %.0f "
              "directions x %.0f basis functions = %.2f GFLOP in %.1f ms: %.1f GFLOP/s\n",
              kFlopsPerBasisFunction, pixels, directions, basis, gflop, timings.isd_ms,
              timings.isd_ms > 0.0 ? gflop / (timings.isd_ms * 1e-3) : 0.0);
  // The generated shader sums in the swapped order (src/render/isd_shader_source.h), about half the
  // model's flops; the generic one runs the paper's order, which the model describes.
  if (isd.variant != render::IsdVariant::kGenerated) return;
  const render::GeneratedShaderWork work = render::generatedShaderWork(isd.table.lmax);
  const bool pairs = render::hasMirrorPairs(isd.table);
  const int64_t per_pixel = work.flopsPerPixel(static_cast<int>(directions), pairs);
  const double own = pixels * double(per_pixel) * 1e-9;
  std::printf("ISD work (the generated shader's own count, %lld flops per table pixel%s): %.2f GFLOP in %.1f ms: "
              "%.1f GFLOP/s\n",
              static_cast<long long>(per_pixel), pairs ? ", mirror pairs" : "", own, timings.isd_ms,
              timings.isd_ms > 0.0 ? own / (timings.isd_ms * 1e-3) : 0.0);
}

}  // namespace

int runRender(const Words& words) {
  Args args(words,
            {"scene", "env", "out", "png", "width", "height", "camera", "eye", "target", "fov", "exposure",
             "method", "mirror", "device", "ssaa", "env-mode", "lmax", "window", "isd-variant", "isd-directions", "aov", "frames",
             "fxaa-preset", "orbit", "adaptive", "tolerance", "lmax-tolerance", "footprint"},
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
  const render::FrameRequest request = parseMethod(args);
  const std::string env_mode = args.getString("env-mode", "sh");
  if (env_mode != "sh" && env_mode != "full")
    throw Error(ExitCode::kUsage, "--env-mode must be 'sh' or 'full' (got '" + env_mode + "')");
  PrecomputeOptions precompute_options;
  precompute_options.cubemap = request.method == render::Method::kCubemap;
  precompute_options.isd = request.method == render::Method::kIsd;
  precompute_options.env_full = env_mode == "full";
  const std::string lmax_text = args.getString("lmax", "15");
  precompute_options.lmax = lmax_text == "auto" ? 0 : args.getInt("lmax", 15);
  if (lmax_text != "auto" && (precompute_options.lmax < 1 || precompute_options.lmax > render::kMaxIsdDegree))
    throw Error(ExitCode::kUsage, "--lmax must be 'auto' or in 1.." + std::to_string(render::kMaxIsdDegree));
  precompute_options.lmax_tolerance = args.getDouble("lmax-tolerance", 0.05);
  if (!(precompute_options.lmax_tolerance > 0.0 && precompute_options.lmax_tolerance < 1.0))
    throw Error(ExitCode::kUsage, "--lmax-tolerance must be in (0, 1)");
  if (args.has("lmax-tolerance") && lmax_text != "auto")
    throw Error(ExitCode::kUsage, "--lmax-tolerance goes with --lmax auto");
  precompute_options.window = sh::parseWindow(args.getString("window", "hann"));
  precompute_options.variant = args.getString("isd-variant", "auto");
  if (precompute_options.variant != "auto" && precompute_options.variant != "generated" &&
      precompute_options.variant != "generic")
    throw Error(ExitCode::kUsage, "--isd-variant must be 'auto', 'generated' or 'generic'");
  const std::string directions = args.getString("isd-directions", "pairs");
  if (directions != "pairs" && directions != "general")
    throw Error(ExitCode::kUsage, "--isd-directions must be 'pairs' or 'general' (got '" + directions + "')");
  if (args.has("isd-directions") && request.method != render::Method::kIsd)
    throw Error(ExitCode::kUsage, "--isd-directions goes with --method isd");
  precompute_options.directions =
      directions == "pairs" ? sh::DirectionUsage::kMirrorPairs : sh::DirectionUsage::kMinimumNorm;
  const int frames = args.getInt("frames", 1);
  if (frames < 1 || frames > 1000) throw Error(ExitCode::kUsage, "--frames must be in 1..1000");
  const std::string mirror = args.getString("mirror", "all");
  if (mirror != "all" && mirror != "metallic")
    throw Error(ExitCode::kUsage, "--mirror must be 'all' or 'metallic' (got '" + mirror + "')");
  if (args.has("aov") && request.method != render::Method::kIsd && request.method != render::Method::kCubemap)
    throw Error(ExitCode::kUsage, "--aov shows the ISD kernel: use it with --method isd");

  precompute_options.adaptive = args.getString("adaptive", "on");
  const std::string& adaptive = precompute_options.adaptive;
  if (adaptive != "on" && adaptive != "off" && adaptive != "bands")
    throw Error(ExitCode::kUsage, "--adaptive must be 'on', 'off' or 'bands' (got '" + adaptive + "')");
  if ((args.has("adaptive") || args.has("tolerance")) && request.method != render::Method::kIsd)
    throw Error(ExitCode::kUsage, "--adaptive and --tolerance go with --method isd");
  precompute_options.adaptive_params.tolerance = args.getDouble("tolerance", 0.01);
  if (!(precompute_options.adaptive_params.tolerance >= 0.0 && precompute_options.adaptive_params.tolerance <= 1.0))
    throw Error(ExitCode::kUsage, "--tolerance must be in [0, 1]");

  const std::string footprint = args.getString("footprint", "1x");
  if (footprint != "1x" && footprint != "2x")
    throw Error(ExitCode::kUsage, "--footprint must be '1x' or '2x' (got '" + footprint + "')");
  if (args.has("footprint") && request.method != render::Method::kIsd && request.method != render::Method::kCubemap)
    throw Error(ExitCode::kUsage, "--footprint goes with --method isd or cubemap");

  std::optional<std::filesystem::path> exr_path, png_path;
  if (auto out = args.get("out")) exr_path = *out;
  if (auto png = args.get("png")) png_path = *png;
  if (!exr_path && !png_path) {
    exr_path = "out/render.exr";
    png_path = "out/render.png";
  }
  // An output that cannot be written fails now, not after the render (minutes for SSAA 16x16).
  if (exr_path) io::checkWritable(*exr_path);
  if (png_path) io::checkWritable(*png_path);
  if (auto aov = args.get("aov")) io::checkWritable(std::filesystem::path(*aov) / "sigmas.exr");

  auto start = std::chrono::steady_clock::now();
  RenderInputs inputs = loadRenderInputs(args);
  std::printf("scene: %s (%zu triangles), envmap: %s (%dx%d)\n", inputs.scene.source.c_str(),
              inputs.scene.triangleCount(), inputs.envmap_source.c_str(), inputs.envmap.width,
              inputs.envmap.height);
  for (const auto& warning : inputs.scene.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  scene::Camera camera = chooseCamera(args, inputs.scene);
  double load_ms = msSince(start);

  render::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.mirror_mode = mirror == "all" ? shared::kMirrorAll : shared::kMirrorMetallic;
  settings.irradiance_sh = inputs.irradiance_sh;
  settings.fxaa = request.fxaa_preset != 0;
  settings.exposure = static_cast<float>(exposure);
  settings.footprint_scale = footprint == "2x" ? 2 : 1;
  const bool filtered = request.method == render::Method::kIsd || request.method == render::Method::kCubemap;
  if (filtered && !render::sceneHasMirrors(inputs.scene, settings.mirror_mode))
    std::printf("no mirror surfaces in %s (--mirror %s): no curvature, ISD or cube-map pass is built; the "
                "image is the plain shading\n", inputs.scene.source.c_str(), mirror.c_str());
  const Precomputed precomputed = precompute(precompute_options, inputs.envmap, inputs.scene, settings);
  const std::string& variant_name = precomputed.variant;
  std::printf("precomputation: %.1f ms\n", precomputed.ms);

  gpu::ContextOptions options;
  options.device_substring = args.getString("device", "");
  options.force_validation = args.has("validation");
  gpu::Context context(options);
  render::checkResolution(context, width, height);
  start = std::chrono::steady_clock::now();
  render::Renderer renderer(context, inputs.scene, precomputed.shadingEnvmap(inputs.envmap), settings);
  double setup_ms = msSince(start);
  if (settings.isd)
    std::printf("ISD shaders (%s, %d pipelines, set up in %.0f ms): %s\n", variant_name.c_str(),
                renderer.isdPipelineCount(), setup_ms,
                variant_name == "generic" ? "built with the project"
                : renderer.isdShaderFromCache()
                    ? "SPIR-V reused from the cache"
                    : ("generated and compiled in " + std::to_string(static_cast<int>(renderer.isdShaderGenerationMs())) +
                       " ms").c_str());

  if (settings.cubemap)
    std::printf("cube map: %.0fx anisotropic filtering%s\n", renderer.cubemapAnisotropy(),
                renderer.cubemapAnisotropy() == 1.0f && context.deviceName().find("llvmpipe") != std::string::npos
                    ? " (off: llvmpipe's anisotropic cube filtering is wrong, docs/method.md)"
                    : "");
  render::CameraFrame frame = render::makeCameraFrame(camera, width, height, nearPlaneFor(inputs.scene, camera));
  std::vector<render::FrameTimings> timings(frames);
  ImageRGB image;
  for (int i = 0; i < frames; ++i) {
    if (frames > 1) std::printf("\rframe %d/%d", i + 1, frames), std::fflush(stdout);
    image = renderer.render(frame, request, &timings[i]);
  }
  if (frames > 1) std::printf("\n");
  std::vector<render::FrameTimings> sorted = timings;
  std::sort(sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.frame_ms < b.frame_ms; });
  const render::FrameTimings& median = sorted[sorted.size() / 2];

  if (exr_path) io::writeExr(*exr_path, image);
  if (png_path) io::writePng(*png_path, image, static_cast<float>(exposure));
  if (args.has("aov") && renderer.hasCurvaturePass()) writeAovs(*args.get("aov"), renderer.readKernelImages());
  if (args.has("aov") && !renderer.hasCurvaturePass()) std::printf("no AOVs: the scene has no mirror pixels to filter\n");
  std::printf("rendered %dx%d, method %s: load %.1f ms, GPU setup %.1f ms, frame %.1f ms%s", width, height,
              methodName(request).c_str(), load_ms, setup_ms, median.frame_ms, frames > 1 ? " (median)" : "");
  if (request.method == render::Method::kSsaa)
    std::printf(" (%d samples; G-buffer passes %.1f ms by Vulkan timestamps)\n", request.ssaa * request.ssaa,
                median.gbuffer_timestamp_ms);
  else
    std::printf(" (G-buffer %.1f%s [Vulkan timestamps %.1f], shading %.1f, curvature %.1f, ISD %.1f%s, FXAA %.1f ms)\n", median.gbuffer_ms,
                settings.footprint_scale == 2 ? (" + 2x " + std::to_string(median.footprint_gbuffer_ms).substr(0, 5)).c_str() : "",
                median.gbuffer_timestamp_ms, median.shade_ms, median.curvature_ms, median.isd_ms,
                settings.residual ? (" incl. residual " + std::to_string(median.residual_ms).substr(0, 5)).c_str() : "",
                median.fxaa_ms);
  if (settings.isd && !settings.adaptive_paths)
    std::printf("ISD paths: %u table, %u delta (below the table), %u clamped to the widest entry\n",
                median.isd_paths.table, median.isd_paths.delta, median.isd_paths.clamped_top);
  if (settings.isd && !settings.adaptive_paths && !settings.residual) printIsdWork(*settings.isd, median);
  if (settings.adaptive_paths) std::printf("%s\n", render::adaptiveStatistics(*settings.adaptive_paths, median).c_str());
  if (settings.isd && settings.residual && request.method == render::Method::kIsd)
    std::printf("residual taps: %u of %u mirror pixels mapped exactly (near a pole or very wide), the rest by the series\n",
                median.residual_exact_pixels, median.mirror_pixels);
  if (exr_path) std::printf("wrote %s\n", exr_path->string().c_str());
  if (png_path) std::printf("wrote %s\n", png_path->string().c_str());
  return 0;
}

}  // namespace isd::app
