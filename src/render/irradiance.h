// Diffuse lighting from the envmap: its band 0-2 SH (the math core's projection) convolved with the
// clamped cosine (Ramamoorthi and Hanrahan 2001: A_0 = pi, A_1 = 2pi/3, A_2 = pi/4) and divided by
// pi, so that outgoing radiance = albedo * sum_lk c_l^k y_l^k(n) (shaders/include/sh_band2.glsl).
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "core/image.h"

namespace isd::render {

std::array<glm::vec3, 9> diffuseIrradianceSh(const ImageRGB& envmap);

}  // namespace isd::render
