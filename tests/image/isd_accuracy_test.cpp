// The ISD pass on the GPU against an independent double-precision evaluation of the same per-pixel
// kernel: the test reads back each pixel's kernel (r, t, sigma_major, sigma_minor) and result,
// interpolates the same table in double, rotates the directions, and evaluates E_l with the math
// core's double SH (a different recurrence from the shader's Cartesian float one). So the
// difference is the GPU's float arithmetic alone; the bounds are the (5e-4 worst, 1e-5
// median, relative to the pixel's brightest channel). Runs at L = 15 and 30 (both variants at 15) and 40 (generic).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/band_limited_env.h"
#include "content/default_envmap.h"
#include "content/default_scene.h"
#include "image/render_fixture.h"
#include "render/camera_setup.h"
#include "render/isd_table.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"
#include "sh/sh_eval.h"

namespace isd::test {
namespace {

constexpr int kWidth = 160, kHeight = 120;

struct CpuIsd {
  const render::IsdTableData& table;
  const sh::ShCoefficientsRGB& env;

  // sum_k e_l^k y_l^k(s) per band, in double.
  std::vector<glm::dvec3> bands(glm::dvec3 world) const {
    glm::dvec3 s(-world.z, -world.x, world.y);
    std::vector<double> y = sh::evaluateSh(env.lmax, s.x, s.y, s.z);
    std::vector<glm::dvec3> out(env.lmax + 1, glm::dvec3(0.0));
    for (int l = 0; l <= env.lmax; ++l)
      for (int k = -l; k <= l; ++k) {
        int i = sh::shIndex(l, k);
        out[l] += y[i] * glm::dvec3(env.rgb[i][0], env.rgb[i][1], env.rgb[i][2]);
      }
    return out;
  }

  // The pass's rules (shaders/isd.comp): delta below the table, clamped above, bilinear inside.
  glm::dvec3 integrate(glm::dvec3 r, glm::dvec3 t, double sigma_major, double sigma_minor) const {
    const int lmax = table.lmax, directions = static_cast<int>(table.directions.size());
    double sigma_position = (std::log(std::max(sigma_major, 1e-30)) - table.log_sigma_min) / table.log_sigma_step;
    if (!(sigma_position >= 0.0)) {
      glm::dvec3 sum(0.0);
      for (const glm::dvec3& band : bands(r)) sum += band;
      return sum;
    }
    sigma_position = std::min(sigma_position, double(table.sigma_count - 1));
    double aspect = std::clamp(sigma_minor / sigma_major, double(table.aspect_min),
                               double(table.aspect_min) + double(table.aspect_step) * (table.aspect_count - 1));
    double aspect_position = (aspect - table.aspect_min) / table.aspect_step;
    int i0 = std::min(int(sigma_position), table.sigma_count - 2), j0 = std::min(int(aspect_position), table.aspect_count - 2);
    double fi = sigma_position - i0, fj = aspect_position - j0;
    auto weight = [&](int i, int j, int l, int m) {
      return double(table.weights[((size_t(j) * table.sigma_count + i) * (lmax + 1) + l) * directions + m]);
    };
    glm::dvec3 b = glm::cross(r, t);
    glm::dvec3 sum(0.0);
    for (int m = 0; m < directions; ++m) {
      glm::dvec3 d(table.directions[m]);
      std::vector<glm::dvec3> e = bands(d.x * t + d.y * b + d.z * r);
      for (int l = 0; l <= lmax; ++l) {
        double w = (1 - fi) * (1 - fj) * weight(i0, j0, l, m) + fi * (1 - fj) * weight(i0 + 1, j0, l, m) +
                   (1 - fi) * fj * weight(i0, j0 + 1, l, m) + fi * fj * weight(i0 + 1, j0 + 1, l, m);
        sum += w * e[l];
      }
    }
    return sum;
  }
};

void checkAgainstCpu(int lmax, render::IsdVariant variant, sh::DirectionUsage usage = sh::kDefaultUsage) {
  std::vector<uint8_t> glb = content::makeDefaultSceneGlb();
  scene::Scene scene = scene::loadGltfFromMemory(glb, ".", "default scene");
  for (auto& material : scene.materials) material.base_color = glm::vec4(1.0f);  // albedo exactly 1
  render::BandLimitedEnv env = render::makeBandLimitedEnv(content::makeDefaultEnvmap(256), lmax, sh::kDefaultWindow);

  render::RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.isd = render::makeIsdSetup(lmax, env.coefficients, variant, usage, nullptr);
  render::Renderer renderer(sharedContext(), scene, env.image, settings);
  render::CameraFrame frame = render::makeCameraFrame(scene.cameras.at(0), kWidth, kHeight, 0.01f);
  render::FrameRequest request;
  request.method = render::Method::kIsd;
  render::FrameTimings timings;
  ImageRGB image = renderer.render(frame, request, &timings);
  render::KernelImages kernel = renderer.readKernelImages();

  CpuIsd cpu{settings.isd->table, env.coefficients};
  std::vector<double> errors;
  int checked_delta = 0;
  // Every 3rd pixel keeps the double evaluation affordable at L = 40; all paths are covered.
  for (int y = 0; y < kHeight; y += 1)
    for (int x = (y % 3); x < kWidth; x += 3) {
      const float* r = kernel.kernel_centre.at(x, y);
      if (r[0] == 0.0f && r[1] == 0.0f && r[2] == 0.0f) continue;  // not a mirror pixel
      const float* t = kernel.major_axis.at(x, y);
      const float* sigmas = kernel.sigmas.at(x, y);
      glm::dvec3 expected = cpu.integrate(glm::dvec3(r[0], r[1], r[2]), glm::dvec3(t[0], t[1], t[2]), sigmas[0], sigmas[1]);
      checked_delta += sigmas[0] < std::exp(settings.isd->table.log_sigma_min);
      const float* got = image.at(x, y);
      double scale = std::max({std::abs(expected.x), std::abs(expected.y), std::abs(expected.z), 1e-6});
      double error = std::max({std::abs(got[0] - expected.x), std::abs(got[1] - expected.y), std::abs(got[2] - expected.z)}) / scale;
      errors.push_back(error);
    }
  ASSERT_GT(errors.size(), 1500u);
  EXPECT_GT(timings.isd_paths.table, 1000u) << "most mirror pixels should use the table";
  std::vector<double> sorted = errors;
  std::sort(sorted.begin(), sorted.end());
  double median = sorted[sorted.size() / 2], worst = sorted.back();
  std::printf("L=%d %s, %s: %zu pixels (%d delta), relative error median %.2e, worst %.2e\n", lmax,
              variant == render::IsdVariant::kGenerated ? "generated" : "generic", sh::usageName(usage), errors.size(),
              checked_delta, median, worst);
  EXPECT_LT(worst, 5e-4);
  EXPECT_LT(median, 1e-5);
}

TEST(IsdAccuracy, GeneratedShaderMatchesDoubleAtL15) { checkAgainstCpu(15, render::IsdVariant::kGenerated); }
TEST(IsdAccuracy, GenericShaderMatchesDoubleAtL15) { checkAgainstCpu(15, render::IsdVariant::kGeneric); }
TEST(IsdAccuracy, GeneratedShaderMatchesDoubleAtL30) { checkAgainstCpu(30, render::IsdVariant::kGenerated); }
TEST(IsdAccuracy, GenericShaderMatchesDoubleAtL30) { checkAgainstCpu(30, render::IsdVariant::kGeneric); }
// Beyond kMaxGeneratedDegree lavapipe cannot compile the unrolled shader in time: generic there.
TEST(IsdAccuracy, GenericShaderMatchesDoubleAtL40) { checkAgainstCpu(40, render::IsdVariant::kGeneric); }
// The general 2L+1 decomposition (`--isd-directions general`), kept for comparison.
TEST(IsdAccuracy, GeneralDirectionsMatchDoubleAtL15) {
  checkAgainstCpu(15, render::IsdVariant::kGenerated, sh::DirectionUsage::kMinimumNorm);
}

}  // namespace
}  // namespace isd::test
