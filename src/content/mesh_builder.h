// Analytic triangle meshes for the default scene: positions, exact (not averaged) normals, UVs and
// a uint32 triangle list. Counter-clockwise winding seen from outside, as glTF expects.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace isd::content {

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;
};

// Unit sphere centred at the origin; `rings` >= 2 latitude bands, `segments` >= 3 longitudes.
MeshData makeUvSphere(int rings, int segments);

// Torus around the local Y axis: ring radius `major_radius`, tube radius `minor_radius`.
MeshData makeTorus(float major_radius, float minor_radius, int major_segments, int minor_segments);

// A square height field y = base_height + h(x, z) over [-half_size, half_size]^2 with `cells`
// quads per side. h superposes concentric waves around `centre` and a fine crossed ripple; the
// normals come from h's analytic gradient, so they are exact at every vertex.
struct RippleWaves {
  glm::vec2 centre{0.0f};
  float radial_amplitude = 0.0f;
  float radial_wavelength = 1.0f;
  float fine_amplitude = 0.0f;
  float fine_wavelength = 1.0f;
};
MeshData makeRippledSurface(float half_size, float base_height, int cells, const RippleWaves& waves);

}  // namespace isd::content
