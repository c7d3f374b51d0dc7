// The full-frequency hybrid (`--method isd --env-mode full`): ISD on E_L plus the residual
// E - E_L filtered over the pixel's footprint. Its seam must be invisible: a flat mirror
// reproduces the full-resolution lookup, a constant envmap comes back unchanged, and along a sweep
// of footprints every band is attenuated once and only once (the part of a band ISD takes and the
// part the residual takes add up to the whole band, with a loss that grows smoothly with width).
// With the 2x G-buffer the four half-pixel footprints must tile a flat mirror's pixel, and on the
// default scene the 2x hybrid must beat SSAA 4x4 against SSAA 16x16 (issue 7's target).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "app/precompute.h"
#include "content/default_envmap.h"
#include "content/default_scene.h"
#include "core/image_metrics.h"
#include "image/render_fixture.h"
#include "render/camera_setup.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"
#include "sh/adaptive_paths.h"
#include "sh/frame.h"
#include "sh/sh_eval.h"
#include "sh/sh_projection.h"

namespace isd::test {
namespace {

struct Hybrid {
  ImageRGB image, lookup, sh_only;  // hybrid, plain full-envmap lookup, ISD of E_L alone
  render::KernelImages kernel;
};

// A renderer set up as `isd render --method isd --env-mode full` sets one up (it shades with the
// full envmap itself).
struct FullMode {
  render::RenderSettings settings;
  std::unique_ptr<render::Renderer> renderer;
};

FullMode fullModeRenderer(const scene::Scene& scene, const ImageRGB& envmap, int width, int height,
                          const std::string& adaptive, sh::Window window, int footprint_scale) {
  app::PrecomputeOptions options;
  options.isd = true;
  options.env_full = true;
  options.adaptive = adaptive;
  options.window = window;
  FullMode mode;
  mode.settings.width = width;
  mode.settings.height = height;
  mode.settings.footprint_scale = footprint_scale;
  app::precompute(options, envmap, scene, mode.settings);
  mode.renderer = std::make_unique<render::Renderer>(sharedContext(), scene, envmap, mode.settings);
  return mode;
}

// Renders `scene` with the hybrid, the full-envmap lookup (`none`, same renderer) and SH-only ISD.
Hybrid renderHybrid(const scene::Scene& scene, const ImageRGB& envmap, const scene::Camera& camera, int width,
                    int height, const std::string& adaptive, sh::Window window = sh::kDefaultWindow,
                    int footprint_scale = 1) {
  FullMode mode = fullModeRenderer(scene, envmap, width, height, adaptive, window, footprint_scale);
  const render::CameraFrame frame = render::makeCameraFrame(camera, width, height, 0.01f);
  Hybrid result;
  result.image = mode.renderer->render(frame, {render::Method::kIsd, 1});
  result.kernel = mode.renderer->readKernelImages();
  result.lookup = mode.renderer->render(frame, {render::Method::kNone, 1});
  mode.settings.residual.reset();
  render::Renderer sh_only(sharedContext(), scene, envmap, mode.settings);
  result.sh_only = sh_only.render(frame, {render::Method::kIsd, 1});
  return result;
}

bool isMirror(const render::KernelImages& kernel, size_t i) {
  return kernel.reflected.texels[3 * i] != 0 || kernel.reflected.texels[3 * i + 1] != 0 ||
         kernel.reflected.texels[3 * i + 2] != 0;
}

double rmsOverMirror(const ImageRGB& a, const ImageRGB& b, const render::KernelImages& kernel) {
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.texels.size() / 3; ++i) {
    if (!isMirror(kernel, i)) continue;
    for (int c = 0; c < 3; ++c) sum += std::pow(a.texels[3 * i + c] - b.texels[3 * i + c], 2.0);
    ++n;
  }
  return std::sqrt(sum / (3.0 * std::max<size_t>(n, 1)));
}

// A flat mirror's footprint is about a pixel, below a texel of the residual cube, so the hybrid is
// E_L(r) + (E - E_L)(r) = E(r) up to resampling the residual through the cube map: it must recover
// nearly all of the detail SH-only ISD loses (bound: 10% of SH-only's RMS difference from the
// plain lookup; measured ~2-4%), on an envmap with sharp edges.
TEST(Hybrid, FlatMirrorReproducesTheFullEnvmapLookup) {
  const glm::vec3 corners[4] = {{-3, -1, 3}, {3, -1, 3}, {3, -1, -3}, {-3, -1, -3}};
  const scene::Scene quad = makeQuadScene(corners, glm::vec3(0, 1, 0), glm::vec3(1.0f));
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.2f, 2.5f);
  camera.target = glm::vec3(0.0f, -0.8f, -1.0f);
  const Hybrid h = renderHybrid(quad, makeTestEnvmap(512), camera, 160, 120, "on");
  const double hybrid_error = rmsOverMirror(h.image, h.lookup, h.kernel);
  const double sh_error = rmsOverMirror(h.sh_only, h.lookup, h.kernel);
  std::printf("flat mirror, RMS difference from the full lookup: hybrid %.5f, SH-only ISD %.5f\n", hybrid_error,
              sh_error);
  ASSERT_GT(sh_error, 0.01);  // the envmap has detail E_15 cannot hold
  EXPECT_LT(hybrid_error, 0.1 * sh_error);
}

// In the hybrid, footprints on the adaptive delta and cubature paths take E itself through the
// residual pass's taps, and no ISD pass runs for them (render/renderer.cpp, shaders/residual.comp):
// on a mirror sphere, whose footprints run from a pixel's width at the centre to wide at the rim,
// both paths hold pixels, and their passes take no time.
TEST(Hybrid, SmallFootprintsTakeTheEnvmapThroughTheResidualPass) {
  const scene::Scene sphere = makeSphereScene(glm::vec3(0.0f), 1.0f, 48, 96, glm::vec3(1.0f));
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.3f, 3.0f);
  camera.target = glm::vec3(0.0f);
  FullMode mode = fullModeRenderer(sphere, makeTestEnvmap(512), 96, 72, "on", sh::kDefaultWindow, 1);
  render::FrameTimings timings;
  mode.renderer->render(render::makeCameraFrame(camera, 96, 72, 0.01f), {render::Method::kIsd, 1}, &timings);
  std::printf("delta pixels %u, cubature pixels %u, residual pass %.1f ms\n", timings.path_pixels[sh::kPathDelta],
              timings.path_pixels[sh::kPathCubature], timings.residual_ms);
  EXPECT_GT(timings.path_pixels[sh::kPathDelta], 0u);
  EXPECT_GT(timings.path_pixels[sh::kPathCubature], 0u);
  EXPECT_EQ(timings.path_ms[sh::kPathDelta], 0.0);
  EXPECT_EQ(timings.path_ms[sh::kPathCubature], 0.0);
  EXPECT_GT(timings.residual_ms, 0.0);
}

// With the 2x G-buffer the residual integrates four half-pixel parallelograms, each through its
// own sample's Jacobian. On a flat mirror the Jacobian barely changes across a pixel, so the four
// tile the pixel's own parallelogram and the 2x hybrid must agree with the 1x one, up to where
// the taps fall (their count and density follow each box's size). Bound: 8% of the detail SH-only
// ISD loses. Measured 4%; with the half-pixel boxes twice their size, 12%.
TEST(Hybrid, HalfPixelFootprintsTileAFlatMirrorsPixel) {
  const glm::vec3 corners[4] = {{-3, -1, 3}, {3, -1, 3}, {3, -1, -3}, {-3, -1, -3}};
  const scene::Scene quad = makeQuadScene(corners, glm::vec3(0, 1, 0), glm::vec3(1.0f));
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.2f, 2.5f);
  camera.target = glm::vec3(0.0f, -0.8f, -1.0f);
  // Few pixels, so that footprints span several texels of the 512-wide map.
  const Hybrid one = renderHybrid(quad, makeTestEnvmap(512), camera, 48, 36, "on", sh::kDefaultWindow, 1);
  const Hybrid two = renderHybrid(quad, makeTestEnvmap(512), camera, 48, 36, "on", sh::kDefaultWindow, 2);
  const double difference = rmsOverMirror(two.image, one.image, one.kernel);
  const double sh_error = rmsOverMirror(one.sh_only, one.image, one.kernel);
  std::printf("flat mirror, 2x against 1x hybrid: RMS %.5f (SH-only ISD against the hybrid: %.5f)\n", difference,
              sh_error);
  ASSERT_GT(sh_error, 0.01);
  EXPECT_LT(difference, 0.08 * sh_error);
}

// The accuracy target on the default scene (sky with a small sun), all methods on the
// full envmap: against SSAA 16x16, the 2x hybrid's interior-mirror RMSE is below SSAA 4x4's.
// Measured at 240x180: SSAA 4x4 0.476, hybrid 0.385 (1x) and 0.138 (2x); the bound asks for 60%
// of SSAA 4x4's.
TEST(Hybrid, TwoTimesFootprintBeatsSupersampling4x4OnTheDefaultScene) {
  const std::vector<uint8_t> glb = content::makeDefaultSceneGlb();
  const scene::Scene scene = scene::loadGltfFromMemory(glb, ".", "default scene");
  const ImageRGB envmap = content::makeDefaultEnvmap(1024);
  const int width = 240, height = 180;
  ImageRGB hybrid[2], mask, reference, ssaa4;
  for (int scale = 1; scale <= 2; ++scale) {
    FullMode mode = fullModeRenderer(scene, envmap, width, height, "on", sh::kDefaultWindow, scale);
    const render::CameraFrame frame = render::makeCameraFrame(scene.cameras.at(0), width, height, 0.01f);
    hybrid[scale - 1] = mode.renderer->render(frame, {render::Method::kIsd, 1});
    if (scale == 1) {
      mask = mode.renderer->readKernelImages().interior_mirror;
      ssaa4 = mode.renderer->render(frame, {render::Method::kSsaa, 4});
      reference = mode.renderer->render(frame, {render::Method::kSsaa, 16});
    }
  }
  const ImageError s4 = compareImages(reference, ssaa4, &mask, 1.0f);
  const ImageError one = compareImages(reference, hybrid[0], &mask, 1.0f);
  const ImageError two = compareImages(reference, hybrid[1], &mask, 1.0f);
  std::printf("interior mirror RMSE vs SSAA16 (full envmap, %zu px): SSAA 4x4 %.4f, hybrid 1x %.4f, 2x %.4f\n",
              two.pixels, s4.rmse_linear, one.rmse_linear, two.rmse_linear);
  ASSERT_GT(two.pixels, 10000u);
  EXPECT_LT(two.rmse_linear, 0.6 * s4.rmse_linear);
}

// The residual pass places most taps by a second-order series of the equirect mapping about the
// footprint's centre, and hands the pixels where that would move a tap by more than a quarter of
// the tap spacing (near a pole, very wide footprints) to a pipeline that maps each tap exactly
// (shaders/residual.comp). On a mirror sphere, whose reflections reach both poles and whose rim
// has the widest footprints, under an envmap of sharp edges, the series image must match the one
// with every tap mapped exactly to within 1.2% of the detail the residual adds (measured 0.71% with
// the 1x footprint, 0.24% with 2x; the first-order series alone gives 5.7% and 2.0%), and both
// pipelines must run.
TEST(Hybrid, SeriesTapsMatchExactTaps) {
  const scene::Scene sphere = makeSphereScene(glm::vec3(0.0f), 1.0f, 48, 96, glm::vec3(1.0f));
  const ImageRGB envmap = makeTestEnvmap(512);
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.4f, 3.5f);
  camera.target = glm::vec3(0.0f);
  const int width = 96, height = 72;
  const render::CameraFrame frame = render::makeCameraFrame(camera, width, height, 0.01f);
  for (int scale = 1; scale <= 2; ++scale) {
    FullMode mode = fullModeRenderer(sphere, envmap, width, height, "on", sh::kDefaultWindow, scale);
    render::FrameTimings series_timings, exact_timings;
    const ImageRGB series = mode.renderer->render(frame, {render::Method::kIsd, 1}, &series_timings);
    const render::KernelImages kernel = mode.renderer->readKernelImages();
    render::RenderSettings settings = mode.settings;
    settings.residual_exact_taps = true;
    const ImageRGB exact = render::Renderer(sharedContext(), sphere, envmap, settings)
                               .render(frame, {render::Method::kIsd, 1}, &exact_timings);
    settings.residual.reset();
    const ImageRGB sh_only = render::Renderer(sharedContext(), sphere, envmap, settings).render(frame, {render::Method::kIsd, 1});
    const double difference = rmsOverMirror(series, exact, kernel);
    const double detail = rmsOverMirror(exact, sh_only, kernel);
    std::printf("%dx footprint: series against exact taps RMS %.5f, the residual's detail %.5f (%.2f%%); "
                "%u of %u mirror pixels mapped exactly\n", scale, difference, detail, 100.0 * difference / detail,
                series_timings.residual_exact_pixels, series_timings.mirror_pixels);
    ASSERT_GT(detail, 0.05);
    EXPECT_LT(difference, 0.012 * detail);
    EXPECT_GT(series_timings.residual_exact_pixels, 0u);
    EXPECT_LT(series_timings.residual_exact_pixels, series_timings.mirror_pixels / 2);
    EXPECT_EQ(exact_timings.residual_exact_pixels, exact_timings.mirror_pixels);
  }
}

// E_L of a constant is the constant (the projection is exact for it) and the residual is zero.
TEST(Hybrid, ConstantEnvmapIsReturnedUnchanged) {
  const scene::Scene sphere = makeSphereScene(glm::vec3(0.0f), 1.0f, 48, 96, glm::vec3(0.8f, 0.6f, 0.4f));
  ImageRGB constant(256, 128);
  for (size_t i = 0; i < constant.texels.size(); i += 3)
    constant.texels[i] = 1.5f, constant.texels[i + 1] = 0.7f, constant.texels[i + 2] = 0.2f;
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.0f, 3.5f);
  camera.target = glm::vec3(0.0f);
  const Hybrid h = renderHybrid(sphere, constant, camera, 96, 72, "on");
  double worst = 0;
  size_t mirrors = 0;
  const float expected[3] = {0.8f * 1.5f, 0.6f * 0.7f, 0.4f * 0.2f};
  for (size_t i = 0; i < h.image.texels.size() / 3; ++i) {
    if (!isMirror(h.kernel, i)) continue;
    ++mirrors;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(h.image.texels[3 * i + c] - expected[c]) / expected[c]));
  }
  ASSERT_GT(mirrors, 1000u);
  EXPECT_LT(worst, 2e-3);  // float ISD sums and the albedo's 16-bit G-buffer storage
}

// The truth, E filtered by a non-negative footprint, is never negative, but the hybrid's two
// parts are filtered by different kernels (a Gaussian for E_L, the box for the residual): around a
// small bright light, where E_L rings below zero and the residual makes up for it, a wide
// footprint can leave their sum negative (PicaPica + studio_small_03: 1,189 pixels, down to -5,
// before the clamp). The hybrid clamps its sum at zero, which can only bring it closer to the
// truth. Here a dark envmap with one small light, on a mirror sphere whose rim has wide footprints:
// SH-only ISD must go negative (the ringing is there), the hybrid never.
TEST(Hybrid, SmallBrightLightNeverGivesNegativeRadiance) {
  const scene::Scene sphere = makeSphereScene(glm::vec3(0.0f), 1.0f, 48, 96, glm::vec3(1.0f));
  ImageRGB envmap(512, 256);
  for (int y = 0; y < envmap.height; ++y)
    for (int x = 0; x < envmap.width; ++x) {
      const bool light = std::abs(x - 300) <= 2 && std::abs(y - 100) <= 2;
      for (int c = 0; c < 3; ++c) envmap.texels[envmap.index(x, y) + c] = light ? 2000.0f : 0.05f;
    }
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.2f, 3.5f);
  camera.target = glm::vec3(0.0f);
  const Hybrid h = renderHybrid(sphere, envmap, camera, 64, 48, "on");
  float hybrid_min = 0, sh_min = 0;
  for (size_t i = 0; i < h.image.texels.size(); ++i) {
    hybrid_min = std::min(hybrid_min, h.image.texels[i]);
    sh_min = std::min(sh_min, h.sh_only.texels[i]);
  }
  std::printf("small bright light: lowest SH-only ISD value %.3f, lowest hybrid value %.3g\n", sh_min, hybrid_min);
  ASSERT_LT(sh_min, -0.25f);
  EXPECT_GE(hybrid_min, 0.0f);
}

// A band-l envmap (plus a constant), seen in a mirror sphere whose footprints range from tiny at
// the centre to wide near the rim. Per footprint bin, the effective attenuation of the band is
// a = sum (I - dc) Y / sum Y^2 with Y the unfiltered band at r. For l = 6 <= L, the Hann window
// sends 69% of the band through ISD (the Gaussian's exact integral) and 31% through the residual
// (a box of the same variance, equal to second order on a smooth band): together a must follow
// the Gaussian's own attenuation, measured by ISD of the unwindowed band alone (E_15 = E exactly
// then); a double-counted part would push a up by up to 31%, a missing one down by as much. For
// l = 24 > L everything is residual: a starts near 1 and falls monotonically with the width.
struct Sweep {
  std::vector<double> sigma, attenuation, gaussian;
};

Sweep attenuationSweep(int l) {
  const int k = l / 2;
  sh::ShCoefficientsRGB band(l, sh::Window::kNone);
  band.rgb[0] = {2.0 * std::sqrt(4.0 * M_PI), 2.0 * std::sqrt(4.0 * M_PI), 2.0 * std::sqrt(4.0 * M_PI)};
  band.rgb[sh::shIndex(l, k)] = {1.0, 1.0, 1.0};
  const ImageRGB envmap = sh::reconstructEquirect(band, 1024, 512);
  const scene::Scene sphere = makeSphereScene(glm::vec3(0.0f), 1.0f, 96, 192, glm::vec3(1.0f));
  std::vector<double> sum_iy(12, 0.0), sum_gy(12, 0.0), sum_yy(12, 0.0), sum_sigma(12, 0.0), count(12, 0.0);
  // Fewer pixels on the sphere give wider footprints: 100, 40 and 20 pixels across.
  for (auto [width, distance] : {std::pair{160, 3.0f}, std::pair{64, 3.0f}, std::pair{64, 6.0f}}) {
    scene::Camera camera;
    camera.eye = glm::vec3(0.0f, 0.3f, distance);
    camera.target = glm::vec3(0.0f);
    camera.yfov_degrees = 40.0f;
    const Hybrid h = renderHybrid(sphere, envmap, camera, width, width * 3 / 4, "off");
    const ImageRGB gaussian = renderHybrid(sphere, envmap, camera, width, width * 3 / 4, "off", sh::Window::kNone).sh_only;
    for (size_t i = 0; i < h.image.texels.size() / 3; ++i) {
      if (h.kernel.interior_mirror.texels[3 * i] == 0) continue;
      const float* r = &h.kernel.kernel_centre.texels[3 * i];
      const sh::Vec3 s = sh::toShFrame({r[0], r[1], r[2]});
      const double y = sh::evaluateSh(l, s.x, s.y, s.z)[sh::shIndex(l, k)];
      const double sigma = h.kernel.sigmas.texels[3 * i];
      const int bin = std::clamp(static_cast<int>(std::floor(std::log2(sigma / 0.004))), 0, 11);
      sum_iy[bin] += (h.image.texels[3 * i + 1] - 2.0) * y;
      sum_gy[bin] += (gaussian.texels[3 * i + 1] - 2.0) * y;
      sum_yy[bin] += y * y;
      sum_sigma[bin] += sigma;
      count[bin] += 1;
    }
  }
  Sweep sweep;
  for (int b = 0; b < 12; ++b)
    if (count[b] >= 100 && sum_yy[b] > 0) {
      sweep.sigma.push_back(sum_sigma[b] / count[b]);
      sweep.attenuation.push_back(sum_iy[b] / sum_yy[b]);
      sweep.gaussian.push_back(sum_gy[b] / sum_yy[b]);
      std::printf("l = %d, sigma_major ~%.4f (%4.0f px): hybrid attenuation %.3f, Gaussian (ISD of E alone) %.3f\n", l,
                  sweep.sigma.back(), count[b], sweep.attenuation.back(), sweep.gaussian.back());
    }
  return sweep;
}

TEST(Hybrid, FootprintSweepAttenuatesEachBandOnce) {
  const Sweep low = attenuationSweep(6);
  ASSERT_GE(low.sigma.size(), 4u);
  for (size_t b = 0; b < low.sigma.size(); ++b) EXPECT_NEAR(low.attenuation[b], low.gaussian[b], 0.02) << low.sigma[b];
  EXPECT_LT(low.gaussian.back(), 0.97);  // the sweep reaches footprints that do attenuate band 6

  const Sweep high = attenuationSweep(24);
  ASSERT_GE(high.sigma.size(), 4u);
  EXPECT_GT(high.attenuation.front(), 0.85);
  EXPECT_LT(high.attenuation.back(), 0.6);
  for (size_t b = 1; b < high.sigma.size(); ++b)
    EXPECT_LE(high.attenuation[b], high.attenuation[b - 1] + 0.03) << high.sigma[b];
}

}  // namespace
}  // namespace isd::test
