#include "render/irradiance.h"

#include "sh/sh_projection.h"

namespace isd::render {

std::array<glm::vec3, 9> diffuseIrradianceSh(const ImageRGB& envmap) {
  constexpr double kCosineBandOverPi[3] = {1.0, 2.0 / 3.0, 0.25};
  sh::ShCoefficientsRGB coefficients = sh::projectEquirect(envmap, 2);
  std::array<glm::vec3, 9> out{};
  for (int l = 0; l <= 2; ++l)
    for (int k = -l; k <= l; ++k) {
      int i = sh::shIndex(l, k);
      for (int c = 0; c < 3; ++c) out[i][c] = static_cast<float>(coefficients.rgb[i][c] * kCosineBandOverPi[l]);
    }
  return out;
}

}  // namespace isd::render
