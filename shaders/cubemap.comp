#version 460
#extension GL_GOOGLE_include_directive : require
// The cube-map baseline (background §7): the same band-limited E_L (or the full envmap) baked
// into a mip-mapped cube map, sampled with textureGrad at the reflected ray using the analytic
// dr/dx, dr/dy of the curvature pass and the device's anisotropic filtering. GLSL defines cube
// gradients on the direction before its projection onto a face, which is what dr is. Overwrites
// mirror pixels of the shading pass's output.
#include "shared.h"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;
layout(set = 0, binding = kBindingCubeReflection, rgba32f) uniform readonly image2D kernel_axis;
layout(set = 0, binding = kBindingCubeDx, rgba32f) uniform readonly image2D reflection_dx;
layout(set = 0, binding = kBindingCubeDy, rgba32f) uniform readonly image2D reflection_dy;
layout(set = 0, binding = kBindingCubeAlbedo, rgba16f) uniform readonly image2D gbuffer_albedo;
layout(set = 0, binding = kBindingCubeMap) uniform samplerCube environment;
layout(set = 0, binding = kBindingCubeOutput, rgba32f) uniform writeonly image2D out_color;
layout(push_constant) uniform Push { CubemapPush push; };
#define PIXEL_LISTS_BINDING kBindingCubeLists
#include "pixel_lists.glsl"

void main() {
  ivec2 pixel;
  if (!listedPixel(kMirrorList, push.size.xy, pixel)) return;
  vec3 r = imageLoad(kernel_axis, pixel).xyz;
  if (r == vec3(0.0)) return;  // no footprint (the curvature pass found none)
  vec3 dx = imageLoad(reflection_dx, pixel).xyz, dy = imageLoad(reflection_dy, pixel).xyz;
  vec3 albedo = imageLoad(gbuffer_albedo, pixel).rgb;
  imageStore(out_color, pixel, vec4(albedo * textureGrad(environment, r, dx, dy).rgb, 1.0));
}
