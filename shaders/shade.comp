#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred shading, `--method none`: the background shows the envmap along the camera ray; a
// mirror pixel shows base colour x envmap along the reflected ray r = v - 2 (v.n) n; with
// `--mirror metallic` a non-metal is diffuse, lit by the envmap's band-2 SH irradiance. For the
// filtered methods it lists the mirror pixels instead (compaction: later passes touch only those).
#include "shared.h"
#include "equirect.glsl"
#include "sh_band2.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

layout(std140, set = 0, binding = kBindingShadeUniforms) uniform Uniforms { ShadeUniforms u; };
layout(set = 0, binding = kBindingGbufferPosition, rgba32f) uniform readonly image2D gbuffer_position;
layout(set = 0, binding = kBindingGbufferNormal, rgba32f) uniform readonly image2D gbuffer_normal;
layout(set = 0, binding = kBindingGbufferAlbedo, rgba16f) uniform readonly image2D gbuffer_albedo;
layout(set = 0, binding = kBindingEnvmap) uniform sampler2D envmap;
layout(set = 0, binding = kBindingShadeOutput, rgba32f) uniform image2D out_color;
layout(push_constant) uniform Push { ShadePush push; };
#define PIXEL_LISTS_BINDING kBindingShadeLists
#include "pixel_lists.glsl"

vec3 cameraRay(ivec2 pixel) {
  vec2 size = vec2(u.size_mode.xy);
  vec2 centre = vec2(pixel) + 0.5 + push.jitter_pixels.xy;
  vec2 ndc = vec2(2.0 * centre.x / size.x - 1.0, 1.0 - 2.0 * centre.y / size.y);
  return normalize(u.forward.xyz + ndc.x * u.right_scaled.xyz + ndc.y * u.up_scaled.xyz);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, u.size_mode.xy))) return;

  vec4 position = imageLoad(gbuffer_position, pixel);
  vec3 color;
  if (position.w == 0.0) {
    color = sampleEquirect(envmap, cameraRay(pixel));
  } else {
    vec3 normal = imageLoad(gbuffer_normal, pixel).xyz;
    vec4 albedo = imageLoad(gbuffer_albedo, pixel);
    bool mirror = u.size_mode.z == kMirrorAll || albedo.a >= 0.5;
    if (mirror && push.accumulate.z != 0.0) {
      appendPixel(kMirrorList, pixel, u.size_mode.xy);  // shaded by the curvature + ISD/cube-map passes
      return;
    } else if (mirror) {
      vec3 view = normalize(position.xyz - u.eye.xyz);
      vec3 reflected = reflect(view, normal);
      color = albedo.rgb * sampleEquirect(envmap, reflected);
    } else {
      color = albedo.rgb * max(evalShBand2(u.irradiance_sh, normal), vec3(0.0));
    }
  }
  color *= push.accumulate.x;
  if (push.accumulate.y != 0.0) color += imageLoad(out_color, pixel).rgb;
  imageStore(out_color, pixel, vec4(color, 1.0));
}
