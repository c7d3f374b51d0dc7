// `isd soak`: many frames in one process, to show that nothing accumulates. The frames cycle
// through the methods (none, ssaa 2x2, adaptive isd, cubemap, isd+fxaa) and, every --phase-frames
// frames, the renderer is rebuilt for the next L of 4, 8, 15 (E_L, tables, generated shaders, cube
// map, all through app::precompute as `isd render` prepares them), the way a benchmark sweep uses
// it. After each phase the resident set (VmRSS) and the device memory the project holds
// (gpu::liveDeviceMemoryBytes, every allocation it makes) are sampled. The first full L cycle is warm-up (caches, driver pools, allocator
// arenas; two cycles when the run has more than three); afterwards device memory must return to
// the same figure for the same L and RSS may not grow more than --rss-slack-mib over the
// warm-up's peak, else the
// command fails (exit 70).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <vector>

#include "app/args.h"
#include "app/commands.h"
#include "app/precompute.h"
#include "app/process_memory.h"
#include "app/render_inputs.h"
#include "core/error.h"
#include "gpu/context.h"
#include "gpu/memory_budget.h"
#include "io/atomic_file.h"
#include "render/camera_setup.h"
#include "render/renderer.h"

namespace isd::app {
namespace {

constexpr const char* kSoakHelp =
    "usage: isd soak [--frames N] [--phase-frames N] [--width W] [--height H] [--rss-slack-mib M]\n"
    "                [--json FILE] [--validation]\n"
    "  renders N frames (default 500) of the default scene (or --scene/--env) in one process,\n"
    "  cycling methods every frame and L over 4, 8, 15 every --phase-frames (default 50) frames,\n"
    "  and fails (exit 70) when resident or device memory grows after the first L cycle.\n";

constexpr int kDegrees[] = {4, 8, 15};

struct PhaseSample {
  int phase, lmax, frames_done;
  uint64_t rss_in_phase, rss_after, device_in_phase, device_after;
};

render::FrameRequest requestFor(int frame) {
  render::FrameRequest request;
  switch (frame % 5) {
    case 0: request.method = render::Method::kNone; break;
    case 1: request.method = render::Method::kSsaa, request.ssaa = 2; break;
    case 2: request.method = render::Method::kIsd; break;
    case 3: request.method = render::Method::kCubemap; break;
    default: request.method = render::Method::kIsd, request.fxaa_preset = 12; break;
  }
  return request;
}

double mib(uint64_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

void writeJson(const std::string& path, const std::vector<PhaseSample>& samples) {
  io::writeFileAtomically(path, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp);
    out << "[\n";
    for (size_t i = 0; i < samples.size(); ++i) {
      const PhaseSample& s = samples[i];
      out << "  {\"phase\": " << s.phase << ", \"lmax\": " << s.lmax << ", \"frames\": " << s.frames_done
          << ", \"rss_in_phase\": " << s.rss_in_phase << ", \"rss_after\": " << s.rss_after
          << ", \"device_in_phase\": " << s.device_in_phase << ", \"device_after\": " << s.device_after << "}"
          << (i + 1 < samples.size() ? ",\n" : "\n");
    }
    out << "]\n";
    out.close();
    if (!out) throw Error(ExitCode::kFileAccess, "cannot write " + path);
  });
}

// Under AddressSanitizer freed memory waits in a quarantine, so RSS is no measure of what is held.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

}  // namespace

int runSoak(const Words& words) {
  Args args(words, {"frames", "phase-frames", "width", "height", "rss-slack-mib", "json", "scene", "env", "device"},
            {"help", "validation"});
  if (args.has("help")) {
    std::fputs(kSoakHelp, stdout);
    return 0;
  }
  useOneMallocArena();  // before the driver starts its threads: RSS then measures what is held
  const int frames = args.getInt("frames", 500);
  const int phase_frames = args.getInt("phase-frames", 50);
  const int width = args.getInt("width", 96), height = args.getInt("height", 72);
  const double slack_mib = args.getDouble("rss-slack-mib", 16.0);
  if (frames < 1 || frames > 100000) throw Error(ExitCode::kUsage, "--frames must be in 1..100000");
  if (phase_frames < 1) throw Error(ExitCode::kUsage, "--phase-frames must be positive");
  const int phases = (frames + phase_frames - 1) / phase_frames;
  // Warm-up: one L cycle, or two when the run is long enough (measured: with adaptive ISD's six
  // pipelines per L, resident memory still rises by ~20 MiB in the second cycle, llvmpipe's JIT
  // and the allocator's arenas settling, then stays flat for every later cycle).
  const int cycle = static_cast<int>(std::size(kDegrees));
  const int warmup_phases = phases > 3 * cycle ? 2 * cycle : cycle;
  if (phases <= warmup_phases)
    throw Error(ExitCode::kUsage, "--frames must cover more than one L cycle (" +
                                      std::to_string(warmup_phases * phase_frames) + " frames) of warm-up");

  const RenderInputs inputs = loadRenderInputs(args);
  gpu::ContextOptions options;
  options.device_substring = args.getString("device", "");
  options.force_validation = args.has("validation");
  gpu::Context context(options);
  render::checkResolution(context, width, height);
  const scene::Camera camera = chooseCamera(args, inputs.scene);
  const render::CameraFrame frame = render::makeCameraFrame(camera, width, height, nearPlaneFor(inputs.scene, camera));

  std::vector<PhaseSample> samples;
  int done = 0;
  for (int phase = 0; phase < phases; ++phase) {
    const int lmax = kDegrees[phase % std::size(kDegrees)];
    PhaseSample sample{phase, lmax, 0, 0, 0, 0, 0};
    {
      // What `isd render` prepares (app/precompute.h): E_L, cube map, adaptive ISD with its buckets.
      PrecomputeOptions choices;
      choices.lmax = lmax;
      choices.cubemap = true;
      choices.isd = true;
      render::RenderSettings settings;
      settings.width = width;
      settings.height = height;
      settings.irradiance_sh = inputs.irradiance_sh;
      settings.fxaa = true;
      const Precomputed pre = precompute(choices, inputs.envmap, inputs.scene, settings);
      render::Renderer renderer(context, inputs.scene, pre.shadingEnvmap(inputs.envmap), settings);
      for (int i = 0; i < phase_frames && done < frames; ++i, ++done) (void)renderer.render(frame, requestFor(done));
      context.checkValidation("soak frames");
      sample.rss_in_phase = residentBytes();
      sample.device_in_phase = gpu::liveDeviceMemoryBytes();
    }
    sample.frames_done = done;
    sample.rss_after = residentBytes();
    sample.device_after = gpu::liveDeviceMemoryBytes();
    samples.push_back(sample);
    std::printf("phase %2d (L=%2d, %4d frames): RSS %.1f MiB in phase, %.1f MiB after; device %.2f MiB in phase, %.2f MiB after\n",
                phase, lmax, done, mib(sample.rss_in_phase), mib(sample.rss_after), mib(sample.device_in_phase),
                mib(sample.device_after));
    std::fflush(stdout);
  }
  if (auto json = args.get("json")) writeJson(*json, samples);

  // Flatness: after warm-up, the same L holds the same device memory, nothing stays allocated
  // between phases, and RSS stays within the slack of its peak during the warm-up. The peak, not
  // the last warm-up phase: llvmpipe's JIT pools and the allocator's per-thread arenas settle at
  // one of two levels about 30 MiB apart from run to run (SoakShort once failed at +26 MiB, the
  // last warm-up phase low and the next one high), which is no growth.
  const PhaseSample& warm = samples[warmup_phases - 1];
  uint64_t rss_warm_peak = 0;
  for (int p = 0; p < warmup_phases; ++p)
    rss_warm_peak = std::max({rss_warm_peak, samples[p].rss_in_phase, samples[p].rss_after});
  uint64_t rss_max = 0;
  std::string failures;
  for (int p = warmup_phases; p < phases; ++p) {
    const PhaseSample& s = samples[p];
    const PhaseSample& same_l = samples[p % cycle];
    rss_max = std::max({rss_max, s.rss_in_phase, s.rss_after});
    if (s.device_in_phase != same_l.device_in_phase || s.device_after != warm.device_after)
      failures += " device memory changed in phase " + std::to_string(p) + ";";
  }
  const double rss_growth = mib(rss_max) - mib(rss_warm_peak);
  std::printf("soak: %d frames, %d phases; after warm-up RSS peak %.1f MiB (%+.1f MiB vs warm-up), device memory "
              "%.2f MiB in phase (peak over the run %.2f MiB), %.2f MiB between phases\n",
              done, phases, mib(rss_max), rss_growth, mib(samples.back().device_in_phase),
              mib(gpu::peakDeviceMemoryBytes()), mib(samples.back().device_after));
  if (kAddressSanitizer)
    std::printf("RSS check skipped: AddressSanitizer's quarantine holds freed memory, so RSS grows by design "
                "(device memory is still checked)\n");
  else if (rss_growth > slack_mib)
    failures += " RSS grew by more than " + std::to_string(slack_mib) + " MiB;";
  if (!failures.empty()) throw Error(ExitCode::kInternal, "soak: memory is not flat:" + failures);
  return 0;
}

}  // namespace isd::app
