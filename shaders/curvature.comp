#version 460
#extension GL_GOOGLE_include_directive : require
// The screen-space curvature buffer and the per-pixel kernel: for each mirror pixel, the
// derivatives of position and normal along x and y from G-buffer neighbours on the same surface,
// then the reflection Jacobian and the anisotropic Gaussian it implies (footprint.glsl).
//
// Difference choice per axis: central when both neighbours are on the same surface (same id, no
// crease) and their depth jumps agree within a factor of 2 (second-order accurate on smooth
// surfaces); else the one-sided difference with the smaller depth jump; if neither neighbour
// qualifies, that axis contributes nothing (the kernel degenerates towards the delta). A step to
// a neighbour across a hard edge (one step of r kHardEdgeStepRatio times its flanks) is not used.
//
// Kernel centre: the mean reflected direction over the pixel box, not the centre's. With the
// second differences r_xx, r_yy of the neighbours' reflected directions (central case only), the
// box mean of r(x, y) ~ r + J (x, y) + (r_xx x^2 + 2 r_xy x y + r_yy y^2) / 2 is
// r + (r_xx + r_yy) / 24 (E[x^2] = 1/12 over a unit box; docs/method.md "Kernel centre"). Where the
// reflection bends across the pixel (a ripple crest seen at a grazing angle) this moves the kernel
// by a good part of its width.
//
// Footprint scale 2 (push.paths.w; `--footprint 2x`): a second G-buffer at twice the resolution
// holds four samples inside each pixel, at offsets (+-1/4, +-1/4). Each gets its own half-pixel
// kernel (the same differences and centre on the fine grid), and the pixel's Gaussian takes the
// mean and covariance of the four: the covariance of a mixture is the mean of the covariances
// plus the spread of the means (docs/method.md "Footprint from a 2x G-buffer").
#include "shared.h"
#include "footprint.glsl"

layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

layout(std140, set = 0, binding = kBindingCurvatureUniforms) uniform Uniforms { ShadeUniforms u; };
layout(set = 0, binding = kBindingCurvaturePosition, rgba32f) uniform readonly image2D gbuffer_position;
layout(set = 0, binding = kBindingCurvatureNormal, rgba32f) uniform readonly image2D gbuffer_normal;
layout(set = 0, binding = kBindingCurvatureAlbedo, rgba16f) uniform readonly image2D gbuffer_albedo;
layout(set = 0, binding = kBindingCurvatureFinePosition, rgba32f) uniform readonly image2D fine_position;
layout(set = 0, binding = kBindingCurvatureFineNormal, rgba32f) uniform readonly image2D fine_normal;
layout(set = 0, binding = kBindingCurvatureFineCentre, rgba32f) uniform writeonly image2D fine_centre;
layout(set = 0, binding = kBindingCurvatureFineDx, rgba32f) uniform writeonly image2D fine_dx;
layout(set = 0, binding = kBindingCurvatureFineDy, rgba32f) uniform writeonly image2D fine_dy;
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

// `fine`: the 2x G-buffer's grid instead of the frame's.
vec4 positionAt(bool fine, ivec2 pixel) { return fine ? imageLoad(fine_position, pixel) : imageLoad(gbuffer_position, pixel); }
vec3 normalAt(bool fine, ivec2 pixel) { return (fine ? imageLoad(fine_normal, pixel) : imageLoad(gbuffer_normal, pixel)).xyz; }

bool sameSurface(bool fine, ivec2 pixel, float surface_id, vec3 normal, out vec4 position, out vec3 neighbour_normal) {
  ivec2 size = fine ? 2 * u.size_mode.xy : u.size_mode.xy;
  if (any(lessThan(pixel, ivec2(0))) || any(greaterThanEqual(pixel, size))) return false;
  position = positionAt(fine, pixel);
  neighbour_normal = normalAt(fine, pixel);
  return position.w == surface_id && dot(normal, neighbour_normal) >= kCreaseCosine;
}

AxisDifference axisDifference(bool fine, ivec2 pixel, ivec2 step, vec4 position, vec3 normal, float depth,
                              vec3 reflected) {
  vec4 p_plus, p_minus;
  vec3 n_plus, n_minus;
  bool plus_ok = sameSurface(fine, pixel + step, position.w, normal, p_plus, n_plus);
  bool minus_ok = sameSurface(fine, pixel - step, position.w, normal, p_minus, n_minus);
  float jump_plus = plus_ok ? abs(length(p_plus.xyz - u.eye.xyz) - depth) : 0.0;
  float jump_minus = minus_ok ? abs(length(p_minus.xyz - u.eye.xyz) - depth) : 0.0;
  bool central = plus_ok && minus_ok && max(jump_plus, jump_minus) <= 2.0 * min(jump_plus, jump_minus) + 1e-7 * depth;
  // A hard edge (split normals, a jump of the normal under the crease test's 60 degrees) between
  // this pixel and one neighbour shows as one step of r much larger than the steps on both sides
  // of it, where a tight smooth bend spreads over several steps. Such a step is not this pixel's
  // footprint: the difference then takes the other side (docs/method.md "Hard edges").
  vec3 r_plus = vec3(0.0), r_minus = vec3(0.0);  // set wherever the central difference can be used
  if (plus_ok && minus_ok) {
    r_plus = reflectedAt(p_plus.xyz, n_plus);
    r_minus = reflectedAt(p_minus.xyz, n_minus);
    float step_plus = length(r_plus - reflected), step_minus = length(reflected - r_minus);
    vec4 p_far;
    vec3 n_far;
    float far_plus = sameSurface(fine, pixel + 2 * step, position.w, n_plus, p_far, n_far)
                         ? length(reflectedAt(p_far.xyz, n_far) - r_plus) : 0.0;
    float far_minus = sameSurface(fine, pixel - 2 * step, position.w, n_minus, p_far, n_far)
                          ? length(r_minus - reflectedAt(p_far.xyz, n_far)) : 0.0;
    bool edge_plus = step_plus > kHardEdgeMinStep && step_plus > kHardEdgeStepRatio * max(step_minus, far_plus);
    bool edge_minus = step_minus > kHardEdgeMinStep && step_minus > kHardEdgeStepRatio * max(step_plus, far_minus);
    if (edge_plus || edge_minus) {
      central = false;
      plus_ok = !edge_plus;
      minus_ok = !edge_minus;
    }
  }
  AxisDifference d;
  d.usable = plus_ok || minus_ok;
  d.reflected_second = vec3(0.0);
  if (central) {
    d.dp = 0.5 * (p_plus.xyz - p_minus.xyz);
    d.dn = 0.5 * (n_plus - n_minus);
    d.reflected_second = r_plus + r_minus - 2.0 * reflected;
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

// The kernel of one G-buffer sample's own box: its box-mean centre, its reflection Jacobian (per
// sample spacing) and the normal differences.
struct SampleKernel {
  vec3 centre;
  vec3 dr_dx, dr_dy;
  AxisDifference along_x, along_y;
};

SampleKernel sampleKernel(bool fine, ivec2 pixel, vec4 position, vec3 normal) {
  float depth = length(position.xyz - u.eye.xyz);
  vec3 view = (position.xyz - u.eye.xyz) / depth;
  vec3 reflected = normalize(reflect(view, normal));
  SampleKernel k;
  k.along_x = axisDifference(fine, pixel, ivec2(1, 0), position, normal, depth, reflected);
  k.along_y = axisDifference(fine, pixel, ivec2(0, 1), position, normal, depth, reflected);
  k.dr_dx = k.along_x.usable ? reflectionDifferential(view, normal, k.along_x.dp, k.along_x.dn, depth) : vec3(0.0);
  k.dr_dy = k.along_y.usable ? reflectionDifferential(view, normal, k.along_y.dp, k.along_y.dn, depth) : vec3(0.0);
  k.centre = boxMeanDirection(reflected, k.along_x.reflected_second, k.along_y.reflected_second, kPixelFilterVariance);
  return k;
}

// The pixel's Gaussian from the four half-pixel kernels of the 2x G-buffer that lie on the pixel's
// surface. Per sample, over its half-pixel box, the covariance is J_s J_s^T / 12 (J_s per fine
// pixel); the pixel's is their mean plus the covariance of the four centres. `k` is the pixel's
// 1x kernel, returned unchanged where no fine sample is on its surface.
Footprint fineFootprint(ivec2 pixel, float surface_id, inout SampleKernel k) {
  vec3 centres[4], dxs[4], dys[4];
  int count = 0;
  bool keep = push.outputs.x != 0;  // the residual integrates each half-pixel box itself (residual.comp)
  for (int s = 0; s < 4; ++s) {
    ivec2 fine_pixel = 2 * pixel + ivec2(s & 1, s >> 1);
    vec4 position = imageLoad(fine_position, fine_pixel);
    if (position.w != surface_id) {
      if (keep) imageStore(fine_centre, fine_pixel, vec4(0.0));  // off this pixel's surface: the residual skips it
      continue;
    }
    SampleKernel fk = sampleKernel(true, fine_pixel, position, imageLoad(fine_normal, fine_pixel).xyz);
    if (keep) {
      imageStore(fine_centre, fine_pixel, vec4(fk.centre, 1.0));
      imageStore(fine_dx, fine_pixel, vec4(fk.dr_dx, 0.0));
      imageStore(fine_dy, fine_pixel, vec4(fk.dr_dy, 0.0));
    }
    centres[count] = fk.centre;
    dxs[count] = fk.dr_dx;
    dys[count] = fk.dr_dy;
    ++count;
  }
  if (count == 0) return footprintFromJacobian(k.centre, k.dr_dx, k.dr_dy, kPixelFilterVariance);
  vec3 mean = vec3(0.0), dx = vec3(0.0), dy = vec3(0.0);
  for (int s = 0; s < count; ++s) mean += centres[s], dx += dxs[s], dy += dys[s];
  vec3 centre = normalize(mean);
  vec3 t0, b0;
  tangentBasis(centre, t0, b0);
  vec2 mean_tangent = vec2(dot(t0, mean), dot(b0, mean)) / float(count);
  float A = 0.0, B = 0.0, C = 0.0;
  for (int s = 0; s < count; ++s) {
    vec2 jx = vec2(dot(t0, dxs[s]), dot(b0, dxs[s])), jy = vec2(dot(t0, dys[s]), dot(b0, dys[s]));
    vec2 offset = vec2(dot(t0, centres[s]), dot(b0, centres[s])) - mean_tangent;
    A += kPixelFilterVariance * (jx.x * jx.x + jy.x * jy.x) + offset.x * offset.x;
    B += kPixelFilterVariance * (jx.x * jx.y + jy.x * jy.y) + offset.x * offset.y;
    C += kPixelFilterVariance * (jx.y * jx.y + jy.y * jy.y) + offset.y * offset.y;
  }
  k.centre = centre;
  k.dr_dx = 2.0 * dx / float(count);  // per frame pixel, for the cube map and the residual
  k.dr_dy = 2.0 * dy / float(count);
  return footprintFromCovariance(centre, t0, b0, A / float(count), B / float(count), C / float(count));
}

// One invocation per listed mirror pixel (the shading pass's list); the kernel axis image was
// cleared, so every other pixel reads as "not a mirror" (xyz = 0).
void main() {
  ivec2 pixel;
  if (!listedPixel(kMirrorList, u.size_mode.xy, pixel)) return;
  vec4 position = imageLoad(gbuffer_position, pixel);
  SampleKernel k = sampleKernel(false, pixel, position, imageLoad(gbuffer_normal, pixel).xyz);
  Footprint f;
  if (push.paths.w == 2) {
    f = fineFootprint(pixel, position.w, k);
  } else {
    f = footprintFromJacobian(k.centre, k.dr_dx, k.dr_dy, kPixelFilterVariance);
  }
  AxisDifference along_x = k.along_x, along_y = k.along_y;
  vec3 reflected = k.centre, dr_dx = k.dr_dx, dr_dy = k.dr_dy;

  imageStore(kernel_axis, pixel, vec4(reflected, f.sigma_major));
  imageStore(kernel_major, pixel, vec4(f.major_axis, f.sigma_minor));
  imageStore(normal_dx, pixel, vec4(along_x.dn, along_x.usable ? 1.0 : 0.0));
  imageStore(normal_dy, pixel, vec4(along_y.dn, along_y.usable ? 1.0 : 0.0));
  int path = push.paths.x != 0 ? int(adaptivePath(f.sigma_major, f.sigma_minor)) : -1;
  imageStore(reflection_dx, pixel, vec4(dr_dx, float(path)));  // w: the adaptive path, for the residual pass
  imageStore(reflection_dy, pixel, vec4(dr_dy, 0.0));
  if (push.paths.x != 0) appendPixel(kFirstPathList + path, pixel, u.size_mode.xy);
}
