// Shared helpers for the headless image tests: one Vulkan context per test binary (validation on,
// fatal), in-code scenes, and a CPU oracle for envmap lookups that follows docs/conventions.md.
#pragma once

#include <memory>

#include <glm/glm.hpp>

#include "core/image.h"
#include "gpu/context.h"
#include "scene/scene.h"

namespace isd::test {

gpu::Context& sharedContext();

// A deterministic envmap with smooth gradients and sharp detail, W x W/2.
ImageRGB makeTestEnvmap(int width);

// A quad (two triangles) from four corners in counter-clockwise order seen from the side its
// normal points to.
scene::Scene makeQuadScene(const glm::vec3 corners[4], glm::vec3 normal, glm::vec3 base_color, float metallic = 1.0f);

// A UV sphere with exact normals (p - centre)/radius at its vertices.
scene::Scene makeSphereScene(glm::vec3 centre, float radius, int rings, int segments, glm::vec3 base_color);

// Bilinear envmap lookup along a world direction, u wrapping, v clamping, texel centres at
// (i+0.5)/W. `texel_range` receives, per channel, max - min over the 4x4 texels around the
// sample, which bounds how much a sub-texel error in the lookup position can change the result.
glm::vec3 sampleEquirectCpu(const ImageRGB& envmap, glm::vec3 direction, glm::vec3* texel_range = nullptr);

}  // namespace isd::test
