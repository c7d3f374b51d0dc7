#include "mesh_builder.h"

#include <cmath>

namespace isd::content {
namespace {

constexpr float kPi = 3.14159265358979f;

// Two triangles per grid cell of a (columns+1) x (rows+1) vertex grid stored row by row. Every
// generator orders its parameters so that (row step) x (column step) points outwards, which makes
// (a, c, b) counter-clockwise seen from outside.
void appendGridIndices(MeshData& mesh, int columns, int rows) {
  const uint32_t stride = static_cast<uint32_t>(columns) + 1;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const uint32_t a = static_cast<uint32_t>(row) * stride + static_cast<uint32_t>(column);
      const uint32_t b = a + 1, c = a + stride, d = a + stride + 1;
      mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
}

}  // namespace

MeshData makeUvSphere(int rings, int segments) {
  MeshData mesh;
  // Seam and pole vertices are duplicated so UVs stay continuous; that is what glTF needs.
  for (int ring = 0; ring <= rings; ++ring) {
    const float theta = kPi * static_cast<float>(ring) / static_cast<float>(rings);  // from +Y
    for (int segment = 0; segment <= segments; ++segment) {
      const float phi = 2.0f * kPi * static_cast<float>(segment) / static_cast<float>(segments);
      const glm::vec3 direction(std::sin(theta) * std::sin(phi), std::cos(theta),
                                std::sin(theta) * std::cos(phi));
      mesh.positions.push_back(direction);
      mesh.normals.push_back(direction);
      mesh.uvs.emplace_back(static_cast<float>(segment) / static_cast<float>(segments),
                            static_cast<float>(ring) / static_cast<float>(rings));
    }
  }
  appendGridIndices(mesh, segments, rings);
  return mesh;
}

MeshData makeTorus(float major_radius, float minor_radius, int major_segments, int minor_segments) {
  MeshData mesh;
  for (int i = 0; i <= major_segments; ++i) {
    const float around = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(major_segments);
    const glm::vec3 ring_direction(std::sin(around), 0.0f, std::cos(around));
    for (int j = 0; j <= minor_segments; ++j) {
      const float tube = 2.0f * kPi * static_cast<float>(j) / static_cast<float>(minor_segments);
      const glm::vec3 normal = std::cos(tube) * ring_direction + glm::vec3(0.0f, std::sin(tube), 0.0f);
      mesh.positions.push_back(major_radius * ring_direction + minor_radius * normal);
      mesh.normals.push_back(normal);
      mesh.uvs.emplace_back(static_cast<float>(i) / static_cast<float>(major_segments),
                            static_cast<float>(j) / static_cast<float>(minor_segments));
    }
  }
  appendGridIndices(mesh, minor_segments, major_segments);
  return mesh;
}

MeshData makeRippledSurface(float half_size, float base_height, int cells, const RippleWaves& waves) {
  MeshData mesh;
  const float radial_k = 2.0f * kPi / waves.radial_wavelength;
  const float fine_k = 2.0f * kPi / waves.fine_wavelength;
  for (int row = 0; row <= cells; ++row) {
    const float z = -half_size + 2.0f * half_size * static_cast<float>(row) / static_cast<float>(cells);
    for (int column = 0; column <= cells; ++column) {
      const float x = -half_size + 2.0f * half_size * static_cast<float>(column) / static_cast<float>(cells);
      const glm::vec2 offset = glm::vec2(x, z) - waves.centre;
      const float r = glm::length(offset);
      // h = A cos(k r) + B sin(k' x) cos(k' z)
      const float height = waves.radial_amplitude * std::cos(radial_k * r) +
                           waves.fine_amplitude * std::sin(fine_k * x) * std::cos(fine_k * z);
      const float radial_slope = -waves.radial_amplitude * radial_k * std::sin(radial_k * r);
      const glm::vec2 radial_gradient = r > 1e-6f ? radial_slope * offset / r : glm::vec2(0.0f);
      const float dh_dx = radial_gradient.x + waves.fine_amplitude * fine_k *
                                                  std::cos(fine_k * x) * std::cos(fine_k * z);
      const float dh_dz = radial_gradient.y - waves.fine_amplitude * fine_k *
                                                  std::sin(fine_k * x) * std::sin(fine_k * z);
      mesh.positions.emplace_back(x, base_height + height, z);
      mesh.normals.push_back(glm::normalize(glm::vec3(-dh_dx, 1.0f, -dh_dz)));
      mesh.uvs.emplace_back(static_cast<float>(column) / static_cast<float>(cells),
                            static_cast<float>(row) / static_cast<float>(cells));
    }
  }
  appendGridIndices(mesh, cells, cells);
  return mesh;
}

}  // namespace isd::content
