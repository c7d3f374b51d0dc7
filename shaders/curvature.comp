#version 460
#extension GL_GOOGLE_include_directive : require
// The screen-space curvature buffer and the per-pixel kernel: for each mirror pixel, the
// derivatives of position and normal along x and y from G-buffer neighbours on the same surface,
// then the reflection Jacobian and the anisotropic Gaussian it implies (footprint.glsl).
//
// Difference choice per axis: central when both neighbours are on the same surface (same id, no
// crease) and their depth jumps agree within a factor of 2 (second-order accurate on smooth
// surfaces); else the one-sided difference with the smaller depth jump; if neither neighbour
// qualifies, that axis contributes nothing (the kernel degenerates towards the delta).
//
// Kernel centre: the mean reflected direction over the pixel box, not the centre's. With the
// second differences r_xx, r_yy of the neighbours' reflected directions (central case only), the
// box mean of r(x, y) ~ r + J (x, y) + (r_xx x^2 + 2 r_xy x y + r_yy y^2) / 2 is
// r + (r_xx + r_yy) / 24 (E[x^2] = 1/12 over a unit box; docs/method.md "Kernel centre"). Where the
// reflection bends across the pixel (a ripple crest seen at a grazing angle) this moves the kernel
// by a good part of its width.
#include "shared.h"
#include "footprint.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

layout(std140, set = 0, binding = kBindingCurvatureUniforms) uniform Uniforms { ShadeUniforms u; };
layout(set = 0, binding = kBindingCurvaturePosition, rgba32f) uniform readonly image2D gbuffer_position;
layout(set = 0, binding = kBindingCurvatureNormal, rgba32f) uniform readonly image2D gbuffer_normal;
layout(set = 0, binding = kBindingCurvatureAlbedo, rgba16f) uniform readonly image2D gbuffer_albedo;
layout(set = 0, binding = kBindingKernelAxis, rgba32f) uniform writeonly image2D kernel_axis;
layout(set = 0, binding = kBindingKernelMajor, rgba32f) uniform writeonly image2D kernel_major;
layout(set = 0, binding = kBindingNormalDx, rgba32f) uniform writeonly image2D normal_dx;
layout(set = 0, binding = kBindingNormalDy, rgba32f) uniform writeonly image2D normal_dy;
layout(set = 0, binding = kBindingReflectionDx, rgba32f) uniform writeonly image2D reflection_dx;
layout(set = 0, binding = kBindingReflectionDy, rgba32f) uniform writeonly image2D reflection_dy;
layout(std430, set = 0, binding = kBindingCurvaturePaths) readonly buffer Paths { uint path_of_cell[]; };
layout(push_constant) uniform Push { CurvaturePush push; };
#define PIXEL_LISTS_BINDING kBindingCurvatureLists
#include "pixel_lists.glsl"

struct AxisDifference {
  vec3 dp;
  vec3 dn;
  vec3 reflected_second;  // r(+step) + r(-step) - 2 r, zero unless both neighbours qualify
  bool usable;
};

vec3 reflectedAt(vec3 position, vec3 normal) { return reflect(normalize(position - u.eye.xyz), normal); }

bool sameSurface(ivec2 pixel, float surface_id, vec3 normal, out vec4 position, out vec3 neighbour_normal) {
  if (any(lessThan(pixel, ivec2(0))) || any(greaterThanEqual(pixel, u.size_mode.xy))) return false;
  position = imageLoad(gbuffer_position, pixel);
  neighbour_normal = imageLoad(gbuffer_normal, pixel).xyz;
  return position.w == surface_id && dot(normal, neighbour_normal) >= kCreaseCosine;
}

AxisDifference axisDifference(ivec2 pixel, ivec2 step, vec4 position, vec3 normal, float depth, vec3 reflected) {
  vec4 p_plus, p_minus;
  vec3 n_plus, n_minus;
  bool plus_ok = sameSurface(pixel + step, position.w, normal, p_plus, n_plus);
  bool minus_ok = sameSurface(pixel - step, position.w, normal, p_minus, n_minus);
  float jump_plus = plus_ok ? abs(length(p_plus.xyz - u.eye.xyz) - depth) : 0.0;
  float jump_minus = minus_ok ? abs(length(p_minus.xyz - u.eye.xyz) - depth) : 0.0;
  AxisDifference d;
  d.usable = plus_ok || minus_ok;
  d.reflected_second = vec3(0.0);
  if (plus_ok && minus_ok && max(jump_plus, jump_minus) <= 2.0 * min(jump_plus, jump_minus) + 1e-7 * depth) {
    d.dp = 0.5 * (p_plus.xyz - p_minus.xyz);
    d.dn = 0.5 * (n_plus - n_minus);
    d.reflected_second = reflectedAt(p_plus.xyz, n_plus) + reflectedAt(p_minus.xyz, n_minus) - 2.0 * reflected;
  } else if (plus_ok && (!minus_ok || jump_plus <= jump_minus)) {
    d.dp = p_plus.xyz - position.xyz;
    d.dn = n_plus - normal;
  } else if (minus_ok) {
    d.dp = position.xyz - p_minus.xyz;
    d.dn = normal - n_minus;
  } else {
    d.dp = vec3(0.0);
    d.dn = vec3(0.0);
  }
  return d;
}

// The adaptive path of a kernel (sh::AdaptivePathTable::lookup): cell i of ln sigma_major, j of
// the aspect; zero, tiny and non-finite widths land in cell 0.
uint adaptivePath(float sigma_major, float sigma_minor) {
  int sigma_cells = push.paths.y, aspect_cells = push.paths.z;
  float position = sigma_major > 0.0 ? (log(sigma_major) - push.path_grid.x) / push.path_grid.y : 0.0;
  int i = position >= 0.0 ? min(int(position), sigma_cells - 1) : 0;
  float aspect = sigma_major > 0.0 ? sigma_minor / sigma_major : 0.0;
  int j = aspect >= 0.0 ? min(int(aspect * float(aspect_cells)), aspect_cells - 1) : 0;
  return path_of_cell[j * sigma_cells + i];
}

// One invocation per listed mirror pixel (the shading pass's list); the kernel axis image was
// cleared, so every other pixel reads as "not a mirror" (xyz = 0).
void main() {
  ivec2 pixel;
  if (!listedPixel(kMirrorList, u.size_mode.xy, pixel)) return;
  vec4 position = imageLoad(gbuffer_position, pixel);
  vec3 normal = imageLoad(gbuffer_normal, pixel).xyz;
  float depth = length(position.xyz - u.eye.xyz);
  vec3 view = (position.xyz - u.eye.xyz) / depth;
  vec3 reflected = normalize(reflect(view, normal));

  AxisDifference along_x = axisDifference(pixel, ivec2(1, 0), position, normal, depth, reflected);
  AxisDifference along_y = axisDifference(pixel, ivec2(0, 1), position, normal, depth, reflected);
  vec3 dr_dx = along_x.usable ? reflectionDifferential(view, normal, along_x.dp, along_x.dn, depth) : vec3(0.0);
  vec3 dr_dy = along_y.usable ? reflectionDifferential(view, normal, along_y.dp, along_y.dn, depth) : vec3(0.0);
  vec3 centre = boxMeanDirection(reflected, along_x.reflected_second, along_y.reflected_second, kPixelFilterVariance);
  Footprint f = footprintFromJacobian(reflected, dr_dx, dr_dy, kPixelFilterVariance);
  f.major_axis = axisOrthogonalTo(centre, f.major_axis);
  reflected = centre;

  imageStore(kernel_axis, pixel, vec4(reflected, f.sigma_major));
  imageStore(kernel_major, pixel, vec4(f.major_axis, f.sigma_minor));
  imageStore(normal_dx, pixel, vec4(along_x.dn, along_x.usable ? 1.0 : 0.0));
  imageStore(normal_dy, pixel, vec4(along_y.dn, along_y.usable ? 1.0 : 0.0));
  imageStore(reflection_dx, pixel, vec4(dr_dx, 0.0));
  imageStore(reflection_dy, pixel, vec4(dr_dy, 0.0));
  if (push.paths.x != 0)
    appendPixel(kFirstPathList + int(adaptivePath(f.sigma_major, f.sigma_minor)), pixel, u.size_mode.xy);
}
