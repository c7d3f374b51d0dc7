// The curvature buffer and the per-pixel kernel against a closed form: on a mirror sphere of
// radius rho, n = (p - c)/rho, so dn/dx = (dp/dx)/rho exactly; and the reflection Jacobian is
// measured independently by differencing the analytically reflected ray r(x, y) of the true
// sphere over a tiny sub-pixel step. The GPU uses one-pixel differences of a tessellated sphere's
// G-buffer, so agreement is limited by O(1/radius_px^2) truncation and the tessellation; pixels
// near the silhouette (grazing, or a neighbourhood off the sphere) are excluded, as the issue asks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "image/render_fixture.h"
#include "render/camera_setup.h"
#include "render/renderer.h"

namespace isd::test {
namespace {

constexpr int kSize = 200;

struct SphereHit {
  bool hit;
  glm::dvec3 p, n, r;
};

SphereHit traceSphere(const render::CameraFrame& frame, double px, double py) {
  glm::dvec3 ndc(2.0 * px / kSize - 1.0, 1.0 - 2.0 * py / kSize, 0.0);
  glm::dvec3 d = glm::normalize(glm::dvec3(frame.forward) + ndc.x * glm::dvec3(frame.right_scaled) +
                                ndc.y * glm::dvec3(frame.up_scaled));
  glm::dvec3 o(frame.eye);
  double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0, disc = b * b - c;
  if (disc <= 0.0) return {false, {}, {}, {}};
  double t = -b - std::sqrt(disc);
  glm::dvec3 p = o + t * d, n = glm::normalize(p);
  return {true, p, n, d - 2.0 * glm::dot(d, n) * n};
}

// sigma_major, sigma_minor of Sigma = J J^T / 12 from the two reflection differentials.
glm::dvec2 sigmasFromDifferentials(glm::dvec3 r, glm::dvec3 dr_dx, glm::dvec3 dr_dy) {
  glm::dvec3 helper = std::abs(r.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  glm::dvec3 t0 = glm::normalize(glm::cross(helper, r)), b0 = glm::cross(r, t0);
  double jxx = glm::dot(t0, dr_dx), jxy = glm::dot(b0, dr_dx), jyx = glm::dot(t0, dr_dy), jyy = glm::dot(b0, dr_dy);
  double A = (jxx * jxx + jyx * jyx) / 12.0, B = (jxx * jxy + jyx * jyy) / 12.0, C = (jxy * jxy + jyy * jyy) / 12.0;
  double root = std::sqrt(0.25 * (A - C) * (A - C) + B * B);
  return {std::sqrt(0.5 * (A + C) + root), std::sqrt(std::max(0.5 * (A + C) - root, 0.0))};
}

render::IsdSetup kernelOnlySetup() {
  // The kernel images do not depend on the table; a zero table of the smallest shape will do.
  render::IsdSetup setup;
  setup.table.lmax = 1;
  setup.table.sigma_count = 2;
  setup.table.aspect_count = 2;
  setup.table.log_sigma_min = -8.0f;
  setup.table.log_sigma_step = 1.0f;
  setup.table.aspect_min = 0.5f;
  setup.table.aspect_step = 0.5f;
  setup.table.directions = {{0, 0, 1, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}};
  setup.table.weights.assign(2 * 2 * 2 * 3, 0.0f);
  setup.env = sh::ShCoefficientsRGB(1, sh::Window::kNone);
  setup.variant = render::IsdVariant::kGeneric;
  return setup;
}

struct RenderedKernels {
  render::CameraFrame frame;
  render::KernelImages kernel;
};

// The per-pixel kernel images of one ISD frame of `scene` seen from `eye` (looking at the origin).
RenderedKernels renderKernels(const scene::Scene& scene, glm::vec3 eye, int footprint_scale) {
  scene::Camera camera;
  camera.eye = eye;
  camera.target = glm::vec3(0.0f);
  camera.yfov_degrees = 35.0f;
  render::RenderSettings settings;
  settings.width = kSize;
  settings.height = kSize;
  settings.isd = kernelOnlySetup();
  settings.footprint_scale = footprint_scale;
  render::Renderer renderer(sharedContext(), scene, makeTestEnvmap(64), settings);
  render::CameraFrame frame = render::makeCameraFrame(camera, kSize, kSize, 0.01f);
  render::FrameRequest request;
  request.method = render::Method::kIsd;
  renderer.render(frame, request);
  return {frame, renderer.readKernelImages()};
}

RenderedKernels renderMirrorSphere(int footprint_scale = 1) {
  const scene::Scene sphere = makeSphereScene(glm::vec3(0.0f), 1.0f, 192, 384, glm::vec3(1.0f));
  return renderKernels(sphere, glm::vec3(0.3f, 0.5f, 4.0f), footprint_scale);
}

bool neighbourhoodOnSphere(const render::CameraFrame& frame, int x, int y, int radius) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx)
      if (!traceSphere(frame, x + dx + 0.5, y + dy + 0.5).hit) return false;
  return true;
}

TEST(Curvature, MirrorSphereMatchesClosedForm) {
  const RenderedKernels rendered = renderMirrorSphere();
  const render::CameraFrame& frame = rendered.frame;
  const render::KernelImages& kernel = rendered.kernel;

  std::vector<double> sigma_errors, normal_errors;
  double worst_sigma = 0.0, worst_normal = 0.0;
  const double h = 1e-3;  // sub-pixel step for the oracle's differences
  for (int y = 2; y < kSize - 2; ++y)
    for (int x = 2; x < kSize - 2; ++x) {
      if (!neighbourhoodOnSphere(frame, x, y, 2)) continue;
      SphereHit centre = traceSphere(frame, x + 0.5, y + 0.5);
      glm::dvec3 view = glm::normalize(centre.p - glm::dvec3(frame.eye));
      if (-glm::dot(view, centre.n) < 0.35) continue;  // within ~70 degrees of grazing
      SphereHit xp = traceSphere(frame, x + 0.5 + h, y + 0.5), xm = traceSphere(frame, x + 0.5 - h, y + 0.5);
      SphereHit yp = traceSphere(frame, x + 0.5, y + 0.5 + h), ym = traceSphere(frame, x + 0.5, y + 0.5 - h);
      glm::dvec3 dn_dx = (xp.n - xm.n) / (2 * h);
      glm::dvec2 expected = sigmasFromDifferentials(centre.r, (xp.r - xm.r) / (2 * h), (yp.r - ym.r) / (2 * h));
      const float* sigmas = kernel.sigmas.at(x, y);
      const float* gpu_dn = kernel.normal_dx.at(x, y);
      double sigma_error = std::max(std::abs(sigmas[0] - expected.x) / expected.x,
                                    std::abs(sigmas[1] - expected.y) / expected.x);
      double normal_error = glm::length(glm::dvec3(gpu_dn[0], gpu_dn[1], gpu_dn[2]) - dn_dx) / glm::length(dn_dx);
      sigma_errors.push_back(sigma_error);
      normal_errors.push_back(normal_error);
      worst_sigma = std::max(worst_sigma, sigma_error);
      worst_normal = std::max(worst_normal, normal_error);
      const float* r = kernel.reflected.at(x, y);
      ASSERT_NEAR(r[0], centre.r.x, 2e-3) << x << "," << y;
      ASSERT_NEAR(r[1], centre.r.y, 2e-3) << x << "," << y;
      ASSERT_NEAR(r[2], centre.r.z, 2e-3) << x << "," << y;
    }
  ASSERT_GT(sigma_errors.size(), 10000u) << "the sphere should cover many interior pixels";
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  RecordProperty("median_sigma_error", std::to_string(median(sigma_errors)));
  // Measured: see docs/results.md; bounds leave 2-3x margin over the measured values.
  EXPECT_LT(median(sigma_errors), 0.01) << "median relative sigma error";
  EXPECT_LT(worst_sigma, 0.05) << "worst relative sigma error";
  EXPECT_LT(median(normal_errors), 0.01) << "median relative dn/dx error";
  EXPECT_LT(worst_normal, 0.05) << "worst relative dn/dx error";
  std::printf("curvature vs closed form: sigma median %.2e worst %.2e; dn/dx median %.2e worst %.2e (%zu px)\n",
              median(sigma_errors), worst_sigma, median(normal_errors), worst_normal, sigma_errors.size());
}

// The box moments of r over one pixel from kRays x kRays analytic rays: the mean direction and
// sqrt(trace) of the covariance on its tangent plane (false if the box leaves the sphere).
bool boxMoments(const render::CameraFrame& frame, int x, int y, glm::dvec3& mean, double& width) {
  constexpr int kRays = 32;
  std::vector<glm::dvec3> rays;
  mean = glm::dvec3(0.0);
  for (int j = 0; j < kRays; ++j)
    for (int i = 0; i < kRays; ++i) {
      SphereHit hit = traceSphere(frame, x + (i + 0.5) / kRays, y + (j + 0.5) / kRays);
      if (!hit.hit) return false;
      rays.push_back(hit.r);
      mean += hit.r;
    }
  mean = glm::normalize(mean);
  double second = 0.0;  // E|r - mean|^2 on the tangent plane
  for (const glm::dvec3& r : rays) {
    glm::dvec3 tangential = r - glm::dot(r, mean) * mean;
    second += glm::dot(tangential, tangential);
  }
  width = std::sqrt(second / rays.size());
  return true;
}

// The kernel centre is the mean reflected direction over the pixel box (curvature.comp), which
// the oracle integrates with 32 x 32 analytic rays per pixel. Near the silhouette, where the
// reflection bends across a pixel, the centre ray is off that mean by milliradians; the kernel
// centre must remove at least half of that offset. Measured: it removes two thirds (1.57e-3 ->
// 5.3e-4 rad on average); the same second-order formula on the true sphere's rays removes nine
// tenths (1.7e-4), so the rest is the tessellated sphere's G-buffer, not the formula.
TEST(Curvature, KernelCentreIsTheBoxMeanOfTheReflectedDirection) {
  const RenderedKernels rendered = renderMirrorSphere();
  double ideal_sum = 0.0, centre_offset_sum = 0.0, kernel_offset_sum = 0.0, worst_kernel_offset = 0.0;
  size_t bent = 0;
  for (int y = 1; y < kSize - 1; ++y)
    for (int x = 1; x < kSize - 1; ++x) {
      // The 3x3 neighbours on the sphere (the curvature pass's central differences) and the
      // whole pixel box on it too.
      if (!neighbourhoodOnSphere(rendered.frame, x, y, 1)) continue;
      glm::dvec3 mean;
      double width;
      if (!boxMoments(rendered.frame, x, y, mean, width)) continue;
      const glm::dvec3 centre = traceSphere(rendered.frame, x + 0.5, y + 0.5).r;
      const float* k = rendered.kernel.kernel_centre.at(x, y);
      // The same second-order centre from the true sphere's rays one pixel apart: what the
      // curvature pass would give without tessellation and float G-buffer positions.
      glm::dvec3 ideal = centre;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        ideal += (traceSphere(rendered.frame, x + dx + 0.5, y + dy + 0.5).r - centre) / 24.0;

      const double centre_offset = std::acos(std::min(1.0, glm::dot(centre, mean)));
      const double kernel_offset = std::acos(std::min(1.0, glm::dot(glm::normalize(glm::dvec3(k[0], k[1], k[2])), mean)));
      worst_kernel_offset = std::max(worst_kernel_offset, kernel_offset);
      if (centre_offset < 1e-3) continue;
      ++bent;
      ideal_sum += std::acos(std::min(1.0, glm::dot(glm::normalize(ideal), mean)));
      centre_offset_sum += centre_offset;
      kernel_offset_sum += kernel_offset;
    }
  std::printf("kernel centre vs box mean of r: %zu pixels bent by > 1 mrad, mean offset of the centre ray %.2e rad, "
              "of the kernel centre %.2e rad (of the analytic sphere's second-order centre %.2e rad); worst kernel "
              "offset %.2e rad\n",
              bent, centre_offset_sum / bent, kernel_offset_sum / bent, ideal_sum / bent, worst_kernel_offset);
  ASSERT_GT(bent, 100u) << "the silhouette band should bend the reflection across many pixels";
  EXPECT_LT(kernel_offset_sum, 0.5 * centre_offset_sum) << "the kernel centre should remove most of the offset";
}

// --footprint 2x (four half-pixel kernels from a 2x G-buffer, moment-matched) must be closer to the
// pixel's true box moments than the 1x kernel where the reflection bends across the pixel: both
// the centre and the width sqrt(sigma_major^2 + sigma_minor^2) = sqrt(trace Sigma). Measured over
// the 472 bent pixels: centre error 5.3e-4 -> 3.8e-4 rad, relative width error 0.041 -> 0.004.
TEST(Curvature, TwoTimesFootprintIsCloserToTheBoxMoments) {
  const RenderedKernels one = renderMirrorSphere(1), two = renderMirrorSphere(2);
  double centre_error[2] = {0, 0}, width_error[2] = {0, 0};
  size_t bent = 0;
  for (int y = 1; y < kSize - 1; ++y)
    for (int x = 1; x < kSize - 1; ++x) {
      if (!neighbourhoodOnSphere(one.frame, x, y, 1)) continue;
      glm::dvec3 mean;
      double width;
      if (!boxMoments(one.frame, x, y, mean, width)) continue;
      const glm::dvec3 centre = traceSphere(one.frame, x + 0.5, y + 0.5).r;
      if (std::acos(std::min(1.0, glm::dot(centre, mean))) < 1e-3) continue;
      ++bent;
      const RenderedKernels* rendered[2] = {&one, &two};
      for (int s = 0; s < 2; ++s) {
        const float* k = rendered[s]->kernel.kernel_centre.at(x, y);
        const float* sigmas = rendered[s]->kernel.sigmas.at(x, y);
        centre_error[s] += std::acos(std::min(1.0, glm::dot(glm::normalize(glm::dvec3(k[0], k[1], k[2])), mean)));
        width_error[s] += std::abs(std::hypot(sigmas[0], sigmas[1]) - width) / width;
      }
    }
  std::printf("box moments, %zu bent pixels: mean centre error 1x %.2e, 2x %.2e rad; mean relative width error 1x "
              "%.3f, 2x %.3f\n",
              bent, centre_error[0] / bent, centre_error[1] / bent, width_error[0] / bent, width_error[1] / bent);
  ASSERT_GT(bent, 100u);
  EXPECT_LT(centre_error[1], 0.9 * centre_error[0]);
  EXPECT_LT(width_error[1], 0.5 * width_error[0]);
}


// A V-shaped mirror fold with split normals: two flat faces of one surface, each tilted 15 degrees,
// meeting in a ridge at x = 0 that falls between columns 99 and 100. The normals jump by 30
// degrees, under the crease test's 60, so the neighbour across the ridge passes the same-surface
// test; its step of r (about 1 rad) is not the pixel's footprint, which on either flat face is the
// view's spread alone. The hard-edge rule (curvature.comp) must take the difference on the pixel's
// own face: sigma_major beside the ridge within 3x of the faces' median. Without the rule, the
// ridge pixels' sigma_major is about 280x the faces' at 1x and 200x at 2x (one-sided across it).
TEST(Curvature, HardEdgeBelowTheCreaseAngleIsNotDifferencedAcross) {
  const float slope = std::tan(15.0f * 3.14159265f / 180.0f);
  const glm::vec3 left[4] = {{-2, -2, -2 * slope}, {0, -2, 0}, {0, 2, 0}, {-2, 2, -2 * slope}};
  const glm::vec3 right[4] = {{0, -2, 0}, {2, -2, -2 * slope}, {2, 2, -2 * slope}, {0, 2, 0}};
  scene::Scene fold = makeQuadScene(left, glm::vec3(-slope, 0, 1), glm::vec3(1.0f));
  const scene::Scene right_face = makeQuadScene(right, glm::vec3(slope, 0, 1), glm::vec3(1.0f));
  const uint32_t offset = uint32_t(fold.vertices.size());
  fold.vertices.insert(fold.vertices.end(), right_face.vertices.begin(), right_face.vertices.end());
  for (uint32_t index : right_face.indices) fold.indices.push_back(offset + index);
  fold.bbox_min = glm::min(fold.bbox_min, right_face.bbox_min);
  fold.bbox_max = glm::max(fold.bbox_max, right_face.bbox_max);

  for (int footprint_scale : {1, 2}) {  // the rule applies on the 2x grid's fine pixels too
    SCOPED_TRACE(testing::Message() << "--footprint " << footprint_scale << "x");
    const render::KernelImages kernel = renderKernels(fold, glm::vec3(0.0f, 0.0f, 4.0f), footprint_scale).kernel;

    std::vector<double> face_sigmas;
    double worst_ridge = 0.0;
    for (int y = 60; y <= 140; ++y) {
      for (int x = 60; x <= 140; ++x)
        if (x <= 90 || x >= 110) face_sigmas.push_back(kernel.sigmas.at(x, y)[0]);
      worst_ridge = std::max({worst_ridge, double(kernel.sigmas.at(99, y)[0]), double(kernel.sigmas.at(100, y)[0])});
    }
    std::nth_element(face_sigmas.begin(), face_sigmas.begin() + face_sigmas.size() / 2, face_sigmas.end());
    const double face_median = face_sigmas[face_sigmas.size() / 2];
    std::printf("V fold, %dx footprint: faces' median sigma_major %.2e rad, worst beside the ridge %.2e rad\n",
                footprint_scale, face_median, worst_ridge);
    ASSERT_GT(face_median, 1e-4) << "the faces should have the view's spread as their footprint";
    EXPECT_LT(worst_ridge, 3.0 * face_median) << "a pixel beside the ridge was differenced across it";
  }
}

}  // namespace
}  // namespace isd::test
