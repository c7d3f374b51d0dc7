// The default envmap: shape, determinism, and that its features are where default_envmap.h says,
// located with the conventions' mapping written out independently here.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "content/default_envmap.h"
#include "io/expect_error.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

double luminance(const float* rgb) { return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]; }

// docs/conventions.md: u = 0.5 + atan2(d.x, -d.z) / 2pi, v = acos(d.y) / pi.
void directionToTexel(const glm::vec3& d, int width, int height, int& column, int& row) {
  const double u = 0.5 + std::atan2(d.x, -d.z) / (2 * kPi);
  const double v = std::acos(d.y) / kPi;
  column = std::min(width - 1, static_cast<int>(u * width));
  row = std::min(height - 1, static_cast<int>(v * height));
}

class DefaultEnvmap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { map_ = new isd::ImageRGB(isd::content::makeDefaultEnvmap()); }
  static void TearDownTestSuite() { delete map_; }
  static isd::ImageRGB* map_;
};
isd::ImageRGB* DefaultEnvmap::map_ = nullptr;

TEST_F(DefaultEnvmap, IsTwoToOneFiniteNonNegativeAndDeterministic) {
  EXPECT_EQ(map_->width, 1024);
  EXPECT_EQ(map_->height, 512);
  for (float value : map_->texels) {
    ASSERT_TRUE(std::isfinite(value));
    ASSERT_GE(value, 0.0f);
  }
  EXPECT_EQ(isd::content::makeDefaultEnvmap().texels, map_->texels);
  const isd::ImageRGB small = isd::content::makeDefaultEnvmap(256);
  EXPECT_EQ(small.width, 256);
  EXPECT_EQ(small.height, 128);
}

TEST_F(DefaultEnvmap, SunIsTheBrightestSpotWhereStated) {
  const glm::vec3 sun = isd::content::defaultSunDirection();
  EXPECT_NEAR(glm::length(sun), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::degrees(std::asin(sun.y)), 38.0f, 1e-3f);  // elevation stated in the header
  EXPECT_GT(sun.z, 0.0f);  // behind the default camera, which looks down -Z

  int sun_column = 0, sun_row = 0;
  directionToTexel(sun, map_->width, map_->height, sun_column, sun_row);
  size_t brightest = 0;
  for (size_t i = 0; i < map_->texels.size(); i += 3)
    if (luminance(&map_->texels[i]) > luminance(&map_->texels[brightest])) brightest = i;
  const int brightest_column = static_cast<int>(brightest / 3 % map_->width);
  const int brightest_row = static_cast<int>(brightest / 3 / map_->width);
  // The disc is ~6 texels across; its centre texel and the brightest one are within 3 texels.
  EXPECT_LE(std::abs(brightest_column - sun_column), 3);
  EXPECT_LE(std::abs(brightest_row - sun_row), 3);
  EXPECT_GT(luminance(map_->at(sun_column, sun_row)), 500.0);

  // ~1000x the sky: compare with the sky 10 degrees below the sun.
  int sky_column = 0, sky_row = 0;
  const float below = std::asin(sun.y) - glm::radians(10.0f);
  const glm::vec3 sky_direction(sun.x / std::cos(std::asin(sun.y)) * std::cos(below), std::sin(below),
                                sun.z / std::cos(std::asin(sun.y)) * std::cos(below));
  directionToTexel(sky_direction, map_->width, map_->height, sky_column, sky_row);
  const double ratio = luminance(map_->at(sun_column, sun_row)) / luminance(map_->at(sky_column, sky_row));
  EXPECT_GT(ratio, 500.0);
  EXPECT_LT(ratio, 5000.0);
}

TEST_F(DefaultEnvmap, SunCoversItsStatedSolidAngle) {
  // Integral of (radiance / sun radiance) over texels brighter than anything else in the map.
  double covered = 0.0;
  for (int row = 0; row < map_->height; ++row) {
    const double theta = kPi * (row + 0.5) / map_->height;
    const double texel_solid_angle = (2 * kPi / map_->width) * (kPi / map_->height) * std::sin(theta);
    for (int column = 0; column < map_->width; ++column) {
      const double red = map_->at(column, row)[0];
      if (red > 40.0) covered += red / isd::content::kDefaultSunRadiance * texel_solid_angle;
    }
  }
  const double radius = glm::radians(isd::content::kDefaultSunAngularRadiusDegrees);
  const double disc = 2 * kPi * (1 - std::cos(radius));
  // The map box-filters 3x3 samples per texel over a ~6-texel disc: the coverage estimate of the
  // rim texels is off by up to 1/9 each, a few percent of the disc in all.
  EXPECT_NEAR(covered, disc, 0.1 * disc);
}

TEST_F(DefaultEnvmap, HasSharpHighContrastHorizonCheckerAndDarkGround) {
  // Row at 1.25 degrees elevation, inside the lower checker row.
  const int row = static_cast<int>((90.0 - 1.25) / 180.0 * map_->height);
  double brightest = 0.0, darkest = 1e30;
  for (int column = 0; column < map_->width; ++column) {
    brightest = std::max(brightest, luminance(map_->at(column, row)));
    darkest = std::min(darkest, luminance(map_->at(column, row)));
  }
  EXPECT_GT(brightest / darkest, 100.0);

  double ground = 0.0, sky = 0.0;
  for (int y = 0; y < map_->height; ++y)
    for (int x = 0; x < map_->width; ++x)
      (y >= map_->height * 3 / 5 ? ground : sky) += luminance(map_->at(x, y));
  EXPECT_LT(ground / (map_->width * map_->height * 2 / 5), 0.1);
  EXPECT_GT(sky / (map_->width * map_->height * 3 / 5), 0.5);
}

TEST(DefaultEnvmapArguments, RejectsBadWidths) {
  for (int width : {0, -2, 15, 17, 20000})
    ISD_EXPECT_ERROR(isd::content::makeDefaultEnvmap(width), isd::ExitCode::kUsage, "width");
}

}  // namespace
