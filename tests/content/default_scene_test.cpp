// The default scene's GLB container and JSON, checked with our own reading of the GLB layout
// (independent of tinygltf), and the analytic meshes it is made of.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "content/default_scene.h"
#include "content/mesh_builder.h"

namespace {

uint32_t readU32(const std::vector<uint8_t>& bytes, size_t offset) {
  return uint32_t{bytes[offset]} | uint32_t{bytes[offset + 1]} << 8 |
         uint32_t{bytes[offset + 2]} << 16 | uint32_t{bytes[offset + 3]} << 24;
}

TEST(DefaultSceneGlb, HasAValidPaddedGlbLayout) {
  const std::vector<uint8_t> glb = isd::content::makeDefaultSceneGlb();
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(std::memcmp(glb.data(), "glTF", 4), 0);
  EXPECT_EQ(readU32(glb, 4), 2u);
  EXPECT_EQ(readU32(glb, 8), glb.size());
  const uint32_t json_length = readU32(glb, 12);
  EXPECT_EQ(readU32(glb, 16), 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(json_length % 4, 0u);
  const size_t bin_header = 20 + json_length;
  ASSERT_LE(bin_header + 8, glb.size());
  const uint32_t bin_length = readU32(glb, bin_header);
  EXPECT_EQ(readU32(glb, bin_header + 4), 0x004E4942u);  // "BIN\0"
  EXPECT_EQ(bin_length % 4, 0u);
  EXPECT_EQ(bin_header + 8 + bin_length, glb.size());
  EXPECT_EQ(isd::content::makeDefaultSceneGlb(), glb);  // deterministic
}

TEST(DefaultSceneGlb, JsonDescribesMirrorsInRangeAndACamera) {
  const std::vector<uint8_t> glb = isd::content::makeDefaultSceneGlb();
  const uint32_t json_length = readU32(glb, 12);
  const nlohmann::json document = nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + json_length);
  const uint64_t bin_length = readU32(glb, 20 + json_length);
  ASSERT_EQ(document["buffers"].size(), 1u);
  EXPECT_LE(document["buffers"][0]["byteLength"].get<uint64_t>(), bin_length);
  for (const auto& view : document["bufferViews"]) {
    EXPECT_LE(view["byteOffset"].get<uint64_t>() + view["byteLength"].get<uint64_t>(), bin_length);
    EXPECT_EQ(view["byteOffset"].get<uint64_t>() % 4, 0u);
  }
  for (const auto& material : document["materials"]) {
    EXPECT_EQ(material["pbrMetallicRoughness"]["metallicFactor"], 1.0);
    EXPECT_EQ(material["pbrMetallicRoughness"]["roughnessFactor"], 0.0);
  }
  EXPECT_GE(document["materials"].size(), 3u);
  ASSERT_EQ(document["cameras"].size(), 1u);
  const auto& perspective = document["cameras"][0]["perspective"];
  EXPECT_NEAR(perspective["yfov"].get<double>(), 40.0 * 3.14159265358979 / 180.0, 1e-6);
  EXPECT_FALSE(perspective.contains("aspectRatio"));
  for (const auto& accessor : document["accessors"]) {
    if (!accessor.contains("min")) continue;  // only POSITION carries bounds
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_GE(accessor["min"][axis].get<double>(), -3.0);
      EXPECT_LE(accessor["max"][axis].get<double>(), 3.0);
    }
  }
}

// Every non-degenerate triangle's geometric normal agrees with its vertex normals: the winding
// is counter-clockwise seen from outside, as glTF requires.
void expectOutwardWinding(const isd::content::MeshData& mesh) {
  size_t checked = 0;
  for (size_t i = 0; i < mesh.indices.size(); i += 3) {
    const glm::vec3& a = mesh.positions[mesh.indices[i]];
    const glm::vec3 edge1 = mesh.positions[mesh.indices[i + 1]] - a;
    const glm::vec3 edge2 = mesh.positions[mesh.indices[i + 2]] - a;
    const glm::vec3 geometric = glm::cross(edge1, edge2);
    // Pole triangles of a UV sphere have two coincident corners: their cross product is rounding
    // noise (sine of the angle < 1e-4), not a direction.
    if (glm::length(geometric) <= 1e-4f * glm::length(edge1) * glm::length(edge2)) continue;
    const glm::vec3 shading = mesh.normals[mesh.indices[i]] + mesh.normals[mesh.indices[i + 1]] +
                              mesh.normals[mesh.indices[i + 2]];
    ASSERT_GT(glm::dot(geometric, shading), 0.0f) << "triangle " << i / 3;
    ++checked;
  }
  EXPECT_GT(checked, mesh.indices.size() / 3 / 2);
}

TEST(DefaultSceneMeshes, SphereTorusAndFloorWindOutwards) {
  expectOutwardWinding(isd::content::makeUvSphere(8, 16));
  expectOutwardWinding(isd::content::makeTorus(0.5f, 0.2f, 24, 12));
  isd::content::RippleWaves waves;
  waves.radial_amplitude = 0.01f;
  waves.radial_wavelength = 0.3f;
  expectOutwardWinding(isd::content::makeRippledSurface(1.0f, 0.0f, 32, waves));
}

TEST(DefaultSceneMeshes, SphereNormalsAreTheUnitPositions) {
  const auto sphere = isd::content::makeUvSphere(12, 24);
  for (size_t i = 0; i < sphere.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(sphere.positions[i]), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(sphere.normals[i], sphere.positions[i]), 0.0f, 1e-6f);
  }
}

TEST(DefaultSceneMeshes, RippleNormalsMatchTheSurfaceAndTiltManyDegrees) {
  isd::content::RippleWaves waves;
  waves.centre = {0.3f, -0.2f};
  waves.radial_amplitude = 0.012f;
  waves.radial_wavelength = 0.3f;
  waves.fine_amplitude = 0.004f;
  waves.fine_wavelength = 0.125f;
  const int cells = 256;
  const auto surface = isd::content::makeRippledSurface(1.0f, -1.0f, cells, waves);
  const int stride = cells + 1;
  float max_tilt_degrees = 0.0f;
  float worst_mismatch_degrees = 0.0f;
  for (int row = 1; row < cells; ++row) {
    for (int column = 1; column < cells; ++column) {
      const int i = row * stride + column;
      const glm::vec3 along_x = surface.positions[i + 1] - surface.positions[i - 1];
      const glm::vec3 along_z = surface.positions[i + stride] - surface.positions[i - stride];
      const glm::vec3 numeric = glm::normalize(glm::cross(along_z, along_x));
      const float mismatch = glm::degrees(std::acos(std::min(1.0f, glm::dot(numeric, surface.normals[i]))));
      worst_mismatch_degrees = std::max(worst_mismatch_degrees, mismatch);
      max_tilt_degrees = std::max(max_tilt_degrees, glm::degrees(std::acos(surface.normals[i].y)));
    }
  }
  // Central differences over 2 cells (0.0078 units) of a 0.125-unit ripple err by
  // ~(2 pi h / lambda)^2 / 6 relative in slope: well under 3 degrees.
  EXPECT_LT(worst_mismatch_degrees, 3.0f);
  // Tilts above 20 degrees swing the reflected direction by over 40 degrees across one ripple.
  EXPECT_GT(max_tilt_degrees, 20.0f);
}

}  // namespace
