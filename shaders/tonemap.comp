#version 460
#extension GL_GOOGLE_include_directive : require
// The fixed display transform of src/core/tonemap.h on the GPU, for FXAA's input:
// rgb = srgb(1 - exp(-exposure c)), a = luma of the display-encoded rgb (FXAA wants perceptual luma).
#include "shared.h"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;
layout(set = 0, binding = kBindingTonemapInput, rgba32f) uniform readonly image2D linear_image;
layout(set = 0, binding = kBindingTonemapOutput, rgba32f) uniform writeonly image2D display_image;
layout(push_constant) uniform Push { TonemapPush push; };

float srgbEncode(float x) {
  x = clamp(x, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(linear_image)))) return;
  vec3 c = max(imageLoad(linear_image, pixel).rgb, vec3(0.0));
  vec3 display;
  for (int i = 0; i < 3; ++i) display[i] = srgbEncode(1.0 - exp(-push.exposure.x * c[i]));
  imageStore(display_image, pixel, vec4(display, dot(display, vec3(0.2126, 0.7152, 0.0722))));
}
