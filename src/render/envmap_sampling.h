// CPU lookups of an environment along a world direction, for baking it into other layouts (the
// cube-map baseline): the equirect image (bilinear, the convention of docs/conventions.md) and
// the SH expansion E_L.
#pragma once

#include <glm/glm.hpp>

#include "core/image.h"
#include "sh/sh_coefficients.h"

namespace isd::render {

glm::vec3 sampleEquirectBilinear(const ImageRGB& envmap, glm::vec3 direction);
glm::vec3 evaluateShAt(const sh::ShCoefficientsRGB& coefficients, glm::vec3 direction);

}  // namespace isd::render
