#version 460
#extension GL_GOOGLE_include_directive : require
// Geometry pass: world-space vertices (flattened by the loader) -> G-buffer attributes.
#include "shared.h"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in uint in_material;
layout(location = 4) in uint in_surface;

layout(push_constant) uniform Push { GbufferPush push; };

layout(location = 0) out vec3 out_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec2 out_uv;
layout(location = 3) flat out uint out_material;
layout(location = 4) flat out uint out_surface;

void main() {
  vec4 clip = push.view_projection * vec4(in_position, 1.0);
  // A sub-pixel jitter moves the whole image, so it is applied after the divide's numerator.
  clip.xy += push.jitter_ndc.xy * clip.w;
  gl_Position = clip;
  out_position = in_position;
  out_normal = in_normal;
  out_uv = in_uv;
  out_material = in_material;
  out_surface = in_surface;
}
