#include "default_envmap.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"

namespace isd::content {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kSunElevationDegrees = 38.0f;
// Azimuth as the conventions measure it: atan2(d.x, -d.z); 0 is -Z (image centre), 180 is +Z.
constexpr float kSunAzimuthDegrees = 150.0f;
constexpr int kCheckerColumns = 48;              // 7.5 degrees per check
constexpr float kCheckerTopDegrees = 5.0f;       // two rows of 2.5 degrees above the horizon
constexpr float kCheckerWhite = 6.0f;
constexpr float kCheckerBlack = 0.02f;

struct Window {
  float azimuth_degrees;  // centre
  float width_degrees;
  float bottom_degrees;
  float top_degrees;
  glm::vec3 radiance;
};
constexpr Window kWindows[] = {
    {-150.0f, 16.0f, 12.0f, 30.0f, {14.0f, 13.0f, 11.0f}},
    {-75.0f, 10.0f, 15.0f, 40.0f, {20.0f, 20.0f, 22.0f}},
    {25.0f, 14.0f, 10.0f, 24.0f, {9.0f, 10.0f, 12.0f}},
    {100.0f, 20.0f, 14.0f, 28.0f, {16.0f, 14.0f, 10.0f}},
};
constexpr float kMullionDegrees = 0.8f;  // dark bars splitting each window into 2 x 2 panes

// Both angles are in [-180, 180], so one wrap brings the difference back into that range.
float azimuthDifference(float a, float b) {
  const float difference = a - b;
  return difference > 180.0f ? difference - 360.0f : (difference < -180.0f ? difference + 360.0f : difference);
}

glm::vec3 skyAndGround(float elevation_degrees) {
  if (elevation_degrees < 0.0f) {
    // Dark ground, a touch lighter towards the horizon.
    const float t = std::min(1.0f, -elevation_degrees / 30.0f);
    return glm::mix(glm::vec3(0.06f, 0.05f, 0.04f), glm::vec3(0.025f, 0.022f, 0.02f), t);
  }
  const float t = std::sqrt(elevation_degrees / 90.0f);
  return glm::mix(glm::vec3(1.2f, 1.15f, 1.05f), glm::vec3(0.25f, 0.45f, 0.9f), t);
}

}  // namespace

glm::vec3 defaultSunDirection() {
  const float elevation = glm::radians(kSunElevationDegrees);
  const float azimuth = glm::radians(kSunAzimuthDegrees);
  // Inverse of u = 0.5 + atan2(d.x, -d.z) / 2pi at elevation asin(d.y).
  return {std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
          -std::cos(elevation) * std::cos(azimuth)};
}

namespace {

// The radiance for a unit direction whose elevation and conventions azimuth are already known
// (the map generator has them per row and column, which saves the inverse trig per sample).
glm::vec3 radianceAt(float elevation, float azimuth, const glm::vec3& direction) {
  // Computed once: this runs for millions of samples.
  static const glm::vec3 sun_direction = defaultSunDirection();
  static const float sun_cosine = std::cos(glm::radians(kDefaultSunAngularRadiusDegrees));
  if (glm::dot(direction, sun_direction) >= sun_cosine) return kDefaultSunRadiance * glm::vec3(1.0f, 0.96f, 0.9f);

  if (elevation >= 0.0f && elevation < kCheckerTopDegrees) {
    const int column = static_cast<int>(std::floor((azimuth + 180.0f) / 360.0f * kCheckerColumns));
    const int row = elevation < kCheckerTopDegrees / 2 ? 0 : 1;
    return glm::vec3((column + row) % 2 == 0 ? kCheckerWhite : kCheckerBlack);
  }

  for (const Window& window : kWindows) {
    if (elevation < window.bottom_degrees || elevation > window.top_degrees) continue;
    const float across = azimuthDifference(azimuth, window.azimuth_degrees);
    if (std::abs(across) > window.width_degrees / 2) continue;
    const float middle = (window.bottom_degrees + window.top_degrees) / 2;
    const bool mullion = std::abs(across) < kMullionDegrees / 2 ||
                         std::abs(elevation - middle) < kMullionDegrees / 2;
    return mullion ? glm::vec3(0.01f) : window.radiance;
  }

  // A thin overhead light strip, 2 degrees wide, across 120 degrees of azimuth.
  if (elevation > 55.0f && elevation < 57.0f && std::abs(azimuth) < 60.0f)
    return glm::vec3(30.0f, 30.0f, 32.0f);

  return skyAndGround(elevation);
}

}  // namespace

glm::vec3 defaultEnvironmentRadiance(const glm::vec3& direction) {
  const float elevation = glm::degrees(std::asin(glm::clamp(direction.y, -1.0f, 1.0f)));
  const float azimuth = glm::degrees(std::atan2(direction.x, -direction.z));
  return radianceAt(elevation, azimuth, direction);
}

ImageRGB makeDefaultEnvmap(int width) {
  if (width < 16 || width > 16384 || width % 2 != 0)
    throw Error(ExitCode::kUsage, "default envmap width must be even and in [16, 16384], got " +
                                      std::to_string(width));
  ImageRGB image(width, width / 2);
  // 3 x 3 samples per texel box-filter the sharp edges (sun rim, checks), so the map is the
  // average radiance over each texel rather than a point sample of it.
  constexpr int kSamples = 3;
  // Sample rows and columns are shared by whole rows/columns of texels: their angles and sines
  // are computed once. Conventions: theta = pi v from +Y; atan2(d.x, -d.z) = phi = 2 pi (u - 0.5).
  struct Angle {
    float degrees, sine, cosine;
  };
  auto angles = [](int count, float start, float span) {
    std::vector<Angle> out(static_cast<size_t>(count) * kSamples);
    for (size_t k = 0; k < out.size(); ++k) {
      const float radians = start + span * (static_cast<float>(k) + 0.5f) / static_cast<float>(out.size());
      out[k] = {glm::degrees(radians), std::sin(radians), std::cos(radians)};
    }
    return out;
  };
  const std::vector<Angle> thetas = angles(image.height, 0.0f, kPi);
  const std::vector<Angle> phis = angles(image.width, -kPi, 2.0f * kPi);
  for (int j = 0; j < image.height; ++j) {
    for (int i = 0; i < image.width; ++i) {
      glm::vec3 sum(0.0f);
      for (int sy = 0; sy < kSamples; ++sy) {
        const Angle& theta = thetas[static_cast<size_t>(j) * kSamples + sy];
        for (int sx = 0; sx < kSamples; ++sx) {
          const Angle& phi = phis[static_cast<size_t>(i) * kSamples + sx];
          const glm::vec3 direction(theta.sine * phi.sine, theta.cosine, -theta.sine * phi.cosine);
          sum += radianceAt(90.0f - theta.degrees, phi.degrees, direction);
        }
      }
      const glm::vec3 texel = sum / static_cast<float>(kSamples * kSamples);
      float* out = image.at(i, j);
      out[0] = texel.r;
      out[1] = texel.g;
      out[2] = texel.b;
    }
  }
  return image;
}

}  // namespace isd::content
