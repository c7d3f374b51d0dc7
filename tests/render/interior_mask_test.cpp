// The interior-mirror masks on synthetic G-buffers whose answer is known by construction: a flat
// mirror is interior away from the border; a mesh occluding itself (same surface id, a depth jump
// along the view ray) and a crease (same id, normals 90 degrees apart) are interior for the
// surface id alone but not for the continuity test; a second surface id ends both.
#include <gtest/gtest.h>

#include <vector>

#include "render/interior_mask.h"

namespace isd::test {
namespace {

constexpr int kW = 12, kH = 10;

struct Gbuffer {
  std::vector<float> position = std::vector<float>(4 * kW * kH, 0.0f);
  std::vector<float> normal = std::vector<float>(4 * kW * kH, 0.0f);
  std::vector<bool> mirror = std::vector<bool>(kW * kH, true);
  void set(int x, int y, float px, float py, float pz, float id, float nx, float ny, float nz) {
    float* p = &position[4 * (y * kW + x)];
    p[0] = px, p[1] = py, p[2] = pz, p[3] = id;
    float* n = &normal[4 * (y * kW + x)];
    n[0] = nx, n[1] = ny, n[2] = nz;
  }
};

// A plane z = 0 seen from above, 0.1 units per pixel, surface id 1.
Gbuffer flatMirror() {
  Gbuffer g;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) g.set(x, y, 0.1f * x, 0.1f * y, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f);
  return g;
}

bool on(const ImageRGB& mask, int x, int y) { return mask.at(x, y)[0] > 0.5f; }

TEST(InteriorMask, FlatMirrorIsInteriorExceptTheBorder) {
  Gbuffer g = flatMirror();
  render::InteriorMasks m = render::computeInteriorMasks(kW, kH, g.position, g.normal, g.mirror);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool border = x == 0 || y == 0 || x == kW - 1 || y == kH - 1;
      EXPECT_EQ(on(m.same_surface, x, y), !border) << x << "," << y;
      EXPECT_EQ(on(m.continuous, x, y), !border) << x << "," << y;
    }
}

TEST(InteriorMask, SelfOcclusionAndCreasesAreNotContinuous) {
  Gbuffer g = flatMirror();
  // Columns x >= 6 lie 5 units further down the view ray: the same mesh, occluded in between.
  for (int y = 0; y < kH; ++y)
    for (int x = 6; x < kW; ++x) g.set(x, y, 0.1f * x, 0.1f * y, -5.0f, 1.0f, 0.0f, 0.0f, 1.0f);
  // Rows y >= 7 (left of the step) turn their normal by 90 degrees: a crease, no position jump.
  for (int y = 7; y < kH; ++y)
    for (int x = 0; x < 6; ++x) g.set(x, y, 0.1f * x, 0.1f * y, 0.0f, 1.0f, 1.0f, 0.0f, 0.0f);
  render::InteriorMasks m = render::computeInteriorMasks(kW, kH, g.position, g.normal, g.mirror);
  EXPECT_TRUE(on(m.same_surface, 5, 3) && on(m.same_surface, 6, 3)) << "one surface id across the step";
  EXPECT_FALSE(on(m.continuous, 5, 3)) << "left of the occlusion step";
  EXPECT_FALSE(on(m.continuous, 6, 3)) << "right of the occlusion step";
  EXPECT_TRUE(on(m.continuous, 3, 3)) << "two pixels away from the step";
  EXPECT_TRUE(on(m.continuous, 8, 3)) << "the occluded sheet is smooth itself";
  EXPECT_TRUE(on(m.same_surface, 3, 6));
  EXPECT_FALSE(on(m.continuous, 3, 6)) << "above the crease";
  EXPECT_FALSE(on(m.continuous, 3, 7)) << "below the crease";
  EXPECT_TRUE(on(m.continuous, 3, 5));
}

TEST(InteriorMask, AnotherSurfaceOrANonMirrorEndsBothMasks) {
  Gbuffer g = flatMirror();
  g.set(4, 4, 0.4f, 0.4f, 0.0f, 2.0f, 0.0f, 0.0f, 1.0f);  // same plane, another surface id
  g.mirror[2 * kW + 8] = false;                             // a diffuse pixel
  render::InteriorMasks m = render::computeInteriorMasks(kW, kH, g.position, g.normal, g.mirror);
  for (int y = 3; y <= 5; ++y)
    for (int x = 3; x <= 5; ++x) EXPECT_FALSE(on(m.same_surface, x, y) || on(m.continuous, x, y)) << x << "," << y;
  for (int y = 1; y <= 3; ++y)
    for (int x = 7; x <= 9; ++x) EXPECT_FALSE(on(m.same_surface, x, y) || on(m.continuous, x, y)) << x << "," << y;
  EXPECT_TRUE(on(m.continuous, 7, 6));
}

// A plane seen at a steep angle: perspective grows the steps between rows, but smoothly, so the
// continuity test must not reject it (the far floor of the default scene).
TEST(InteriorMask, GrazingPlaneStaysContinuous) {
  Gbuffer g;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float depth = 10.0f / (1.0f + 0.05f * y);  // a ground plane towards the horizon
      g.set(x, y, 0.01f * x * depth, 0.0f, depth, 1.0f, 0.0f, 1.0f, 0.0f);
    }
  render::InteriorMasks m = render::computeInteriorMasks(kW, kH, g.position, g.normal, g.mirror);
  for (int y = 1; y + 1 < kH; ++y)
    for (int x = 1; x + 1 < kW; ++x) EXPECT_TRUE(on(m.continuous, x, y)) << x << "," << y;
}

}  // namespace
}  // namespace isd::test
