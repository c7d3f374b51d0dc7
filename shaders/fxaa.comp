#version 460
#extension GL_GOOGLE_include_directive : require
// FXAA 3.11, quality path, written from the algorithm's description (Lottes 2011; background §6),
// on the tonemapped image with perceptual luma in alpha:
// 1 contrast test, 2 edge orientation, 3 sub-pixel amount, 4 edge side, 5 end search with the
// preset's step lengths, 6 blend offset, 7 bilinear resolve perpendicular to the edge.
#include "shared.h"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;
layout(set = 0, binding = kBindingFxaaInput) uniform sampler2D display;
layout(set = 0, binding = kBindingFxaaOutput, rgba32f) uniform writeonly image2D out_image;
layout(push_constant) uniform Push { FxaaPush push; };

// Search step lengths in texels: preset 12 (5 taps) and preset 39 (12 taps).
const float kSteps12[5] = float[](1.0, 1.5, 2.0, 4.0, 12.0);
const float kSteps39[12] = float[](1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0);

vec2 texel;  // 1 / size

float lumaAt(vec2 uv) { return textureLod(display, uv, 0.0).a; }
float lumaOffset(vec2 uv, ivec2 offset) { return textureLod(display, uv + vec2(offset) * texel, 0.0).a; }

float stepLength(int i) { return push.shape.z == 39 ? kSteps39[i] : kSteps12[i]; }

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, push.shape.xy))) return;
  texel = 1.0 / vec2(push.shape.xy);
  vec2 uv = (vec2(pixel) + 0.5) * texel;
  vec4 centre = textureLod(display, uv, 0.0);

  // 1. Contrast test on the centre and its four axis neighbours.
  float m = centre.a;
  float n = lumaOffset(uv, ivec2(0, -1)), s = lumaOffset(uv, ivec2(0, 1));
  float e = lumaOffset(uv, ivec2(1, 0)), w = lumaOffset(uv, ivec2(-1, 0));
  float luma_max = max(m, max(max(n, s), max(e, w)));
  float luma_min = min(m, min(min(n, s), min(e, w)));
  float range = luma_max - luma_min;
  if (range < max(push.knobs.z, luma_max * push.knobs.y)) {
    imageStore(out_image, pixel, vec4(centre.rgb, 1.0));
    return;
  }

  // 2. Orientation from second differences (a tie counts as horizontal).
  float nw = lumaOffset(uv, ivec2(-1, -1)), ne = lumaOffset(uv, ivec2(1, -1));
  float sw = lumaOffset(uv, ivec2(-1, 1)), se = lumaOffset(uv, ivec2(1, 1));
  float horizontal_score = abs(nw + sw - 2.0 * w) + 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e);
  float vertical_score = abs(nw + ne - 2.0 * n) + 2.0 * abs(w + e - 2.0 * m) + abs(sw + se - 2.0 * s);
  bool horizontal = horizontal_score >= vertical_score;

  // 3. Sub-pixel amount from a 3x3 low-pass.
  float low_pass = (2.0 * (n + s + e + w) + (nw + ne + sw + se)) / 12.0;
  float subpix = clamp(abs(low_pass - m) / range, 0.0, 1.0);
  subpix = (-2.0 * subpix + 3.0) * subpix * subpix;
  subpix = subpix * subpix * push.knobs.x;

  // 4. Edge side: the neighbour across the edge with the larger step.
  float luma_a = horizontal ? n : w, luma_b = horizontal ? s : e;
  float gradient_a = abs(luma_a - m), gradient_b = abs(luma_b - m);
  bool towards_a = gradient_a >= gradient_b;
  float gradient = max(gradient_a, gradient_b);
  float reference = 0.5 * (m + (towards_a ? luma_a : luma_b));
  // One texel towards the chosen neighbour (a = north or west, b = south or east).
  vec2 across = horizontal ? vec2(0.0, texel.y) : vec2(texel.x, 0.0);
  if (towards_a) across = -across;
  vec2 along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
  vec2 start = uv + 0.5 * across;

  // 5. End search, both directions in lockstep.
  int steps = push.shape.z == 39 ? 12 : 5;
  float threshold = 0.25 * gradient;
  vec2 pos_p = start, pos_n = start;
  float end_p = 0.0, end_n = 0.0;
  bool done_p = false, done_n = false;
  for (int i = 0; i < steps && !(done_p && done_n); ++i) {
    if (!done_p) {
      pos_p += stepLength(i) * along;
      end_p = lumaAt(pos_p) - reference;
      done_p = abs(end_p) >= threshold;
    }
    if (!done_n) {
      pos_n -= stepLength(i) * along;
      end_n = lumaAt(pos_n) - reference;
      done_n = abs(end_n) >= threshold;
    }
  }

  // 6. Blend offset from the nearer end.
  float dist_p = horizontal ? (pos_p.x - uv.x) / texel.x : (pos_p.y - uv.y) / texel.y;
  float dist_n = horizontal ? (uv.x - pos_n.x) / texel.x : (uv.y - pos_n.y) / texel.y;
  bool p_nearer = dist_p < dist_n;
  float nearer = min(dist_p, dist_n);
  float end_luma = p_nearer ? end_p : end_n;
  bool good_span = (end_luma < 0.0) != (m - reference < 0.0);
  float offset = good_span ? 0.5 - nearer / (dist_p + dist_n) : 0.0;
  offset = max(offset, subpix);

  // 7. Resolve: re-sample bilinearly, shifted across the edge.
  vec3 color = textureLod(display, uv + offset * across, 0.0).rgb;
  imageStore(out_image, pixel, vec4(color, 1.0));
}
