#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// The ISD pass (Soler et al. 2015): per mirror pixel, the integral of the envmap against the
// pixel's anisotropic Gaussian, as a sum over the shared direction set d_m rotated into the
// pixel's kernel frame R = [t, r x t, r]:
//   I = sum_l sum_m (pi_l lambda_l^m) sum_k e_l^k y_l^k(R d_m)          (Funk-Hecke, §1.4)
// with pi_l lambda_l^m interpolated bilinearly from the decomposition table in
// (log sigma_major, aspect). Footprints below the table use the delta limit E_L(r); wider ones
// the table's widest entry. One invocation per pixel of a pixel list; kIsdMode (shared.h) says
// which evaluation the list's pixels get: plain ISD decides per pixel as above, the adaptive
// modes apply one path to a list the curvature pass sorted (src/sh/adaptive_paths.h).
#include "shared.h"

layout(constant_id = 0) const int kLmax = 15;
layout(constant_id = 1) const int kIsdMode = kIsdModePlain;
// The table's directions are the centre lobe and mirror pairs 2j-1, 2j with equal weights
// (docs/math.md §3.1; isd_pass.cpp checks the table before it says so).
layout(constant_id = 2) const bool kMirrorPairs = false;
// The table's direction count where the generated shader unrolls its loop over mirror pairs (0:
// a loop over p.grid.z). llvmpipe keeps a value that a loop carries in memory and writes it under
// the execution mask, a load, a blend and a store per accumulator per iteration; unrolled, the
// kernel's accumulators are plain values. isd_pass.cpp decides (docs/method.md "ISD").
layout(constant_id = 3) const int kUnrolledDirections = 0;
layout(local_size_x = kTileSize, local_size_y = kTileSize) in;

layout(std140, set = 0, binding = kBindingIsdParams) uniform Params { IsdParams p; };
layout(set = 0, binding = kBindingIsdKernelAxis, rgba32f) uniform readonly image2D kernel_axis;
layout(set = 0, binding = kBindingIsdKernelMajor, rgba32f) uniform readonly image2D kernel_major;
layout(set = 0, binding = kBindingIsdAlbedo, rgba16f) uniform readonly image2D gbuffer_albedo;
layout(set = 0, binding = kBindingIsdDirections) uniform samplerBuffer directions;
layout(set = 0, binding = kBindingIsdTable) uniform samplerBuffer weights;  // texelFetch: see isd_pass.cpp
layout(std430, set = 0, binding = kBindingIsdEnv) readonly buffer Env { vec4 env[]; };
layout(set = 0, binding = kBindingIsdOutput, rgba32f) uniform writeonly image2D out_color;
layout(std430, set = 0, binding = kBindingIsdStats) buffer Stats { uint path_counts[]; };
#define PIXEL_LISTS_BINDING kBindingIsdLists
#include "pixel_lists.glsl"

// World direction -> SH frame (docs/conventions.md).
vec3 toShFrame(vec3 d) { return vec3(-d.z, -d.x, d.y); }

// The four table cells around a pixel's kernel shape and their bilinear weights.
struct Cells {
  int c00, c10, c01, c11;
  float w00, w10, w01, w11;
};

// pi_l lambda_l^m of the pixel's kernel: the bilinear blend of four table cells.
// Bands are stored four to a vec4 (group g holds l = 4g..4g+3), so one load serves four bands.
const int kBandGroups = (kLmax + 4) / 4;

vec4 groupWeights(Cells cells, int offset) {
  return cells.w00 * texelFetch(weights, cells.c00 + offset) + cells.w10 * texelFetch(weights, cells.c10 + offset) +
         cells.w01 * texelFetch(weights, cells.c01 + offset) + cells.w11 * texelFetch(weights, cells.c11 + offset);
}

// Supplies envBands(s) (bands[l] = E_l(s)) and bandTotal() = sum_l bands[l], and either
// weightedBands(cells, offset) = sum_l weight(l, m) bands[l] (the generic file) or the rotated
// kernel's SH accumulation (the generated one, with literals: ISD_KERNEL_SH).
#include "isd_env_bands.glsl"

vec3 envAt(vec3 world_direction) {
  envBands(toShFrame(world_direction));
  return bandTotal();
}

// Lobe m of the pixel's kernel: the shared direction d_m in the kernel frame, in the SH frame.
vec3 lobe(mat3 frame, int m) { return toShFrame(frame * texelFetch(directions, m).xyz); }

#ifdef ISD_KERNEL_SH
// sum_l sum_k e_l^k K_l^k with K = sum_m w^m y(R d_m) (src/render/isd_shader_source.cpp): the same
// integral with the sums over lobes and over the envmap's coefficients swapped, so that the RGB
// multiply-adds run once per pixel instead of once per lobe. Lobes two at a time.
vec3 tableIntegral(mat3 frame, Cells cells, int direction_count) {
  startKernel(cells, lobe(frame, 0), 0);
  if (kMirrorPairs) {  // one set of table weights serves both lobes of a pair
    if (kUnrolledDirections > 0) {
      // The bound as `m < constant`: written `m + 1 < constant`, Mesa 22.3 did not unroll it.
      [[unroll]] for (int m = 1; m < kUnrolledDirections - 1; m += 2)
        accumulatePair(cells, lobe(frame, m), lobe(frame, m + 1), m * kBandGroups);
    } else {
      for (int m = 1; m + 1 < direction_count; m += 2)
        accumulatePair(cells, lobe(frame, m), lobe(frame, m + 1), m * kBandGroups);
    }
    return kernelDotEnv();
  }
  int m = 1;
  for (; m + 1 < direction_count; m += 2)
    accumulateKernel2(cells, lobe(frame, m), m * kBandGroups, lobe(frame, m + 1), (m + 1) * kBandGroups);
  if (m < direction_count) accumulateKernel1(cells, lobe(frame, m), m * kBandGroups);
  return kernelDotEnv();
}
#else
// The paper's order: each lobe's band sums E_l(R d_m), weighted by pi_l lambda_l^m.
vec3 tableIntegral(mat3 frame, Cells cells, int direction_count) {
  vec3 sum = vec3(0.0);
  for (int m = 0; m < direction_count; ++m) {
    envBands(lobe(frame, m));
    sum += weightedBands(cells, m * kBandGroups);
  }
  return sum;
}
#endif

// r rotated by the azimuthal-equidistant tangent offset (a, b) of the kernel frame.
vec3 tangentOffset(vec3 r, vec3 t, vec3 b, float a_offset, float b_offset) {
  float angle = sqrt(a_offset * a_offset + b_offset * b_offset);
  if (angle == 0.0) return r;
  return cos(angle) * r + (sin(angle) / angle) * (a_offset * t + b_offset * b);
}

// The 5-point Gaussian cubature (adaptive_paths.h): centre 1/3, +-sqrt(3) sigma on each axis 1/6.
vec3 cubature(vec3 r, vec3 t, float sigma_major, float sigma_minor) {
  vec3 b = cross(r, t);
  float step_major = 1.7320508 * sigma_major, step_minor = 1.7320508 * sigma_minor;
#ifdef ISD_KERNEL_SH
  // The five points' kernel in SH, then one dot product with the envmap (as tableIntegral).
  startPointKernel(toShFrame(r));
  accumulatePoints(toShFrame(tangentOffset(r, t, b, step_major, 0.0)), toShFrame(tangentOffset(r, t, b, -step_major, 0.0)));
  accumulatePoints(toShFrame(tangentOffset(r, t, b, 0.0, step_minor)), toShFrame(tangentOffset(r, t, b, 0.0, -step_minor)));
  return kernelDotEnv() / 6.0;
#else
  vec3 sum = envAt(r) * 2.0;
  sum += envAt(tangentOffset(r, t, b, step_major, 0.0)) + envAt(tangentOffset(r, t, b, -step_major, 0.0));
  sum += envAt(tangentOffset(r, t, b, 0.0, step_minor)) + envAt(tangentOffset(r, t, b, 0.0, -step_minor));
  return sum / 6.0;
#endif
}

void main() {
  ivec2 pixel;
  if (!listedPixel(p.size.z, p.size.xy, pixel)) return;
  vec4 axis = imageLoad(kernel_axis, pixel);
  vec4 major = imageLoad(kernel_major, pixel);
  vec3 albedo = imageLoad(gbuffer_albedo, pixel).rgb;
  vec3 r = axis.xyz;
  float sigma_major = axis.w;
  if (kIsdMode == kIsdModeDelta) {
    imageStore(out_color, pixel, vec4(albedo * envAt(r), 1.0));
    return;
  }
  if (kIsdMode == kIsdModeCubature) {
    imageStore(out_color, pixel, vec4(albedo * cubature(r, major.xyz, sigma_major, major.w), 1.0));
    return;
  }

  float sigma_position = (log(max(sigma_major, 1e-30)) - p.range.x) / p.range.y;
  if (!(sigma_position >= 0.0)) {  // below the table (or a zero/NaN footprint): the delta limit
    atomicAdd(path_counts[kIsdPathDelta], 1u);
    imageStore(out_color, pixel, vec4(albedo * envAt(r), 1.0));
    return;
  }
  int sigma_count = p.grid.x, aspect_count = p.grid.y, direction_count = p.grid.z;
  bool clamped = sigma_position > float(sigma_count - 1);
  atomicAdd(path_counts[clamped ? kIsdPathClampedTop : kIsdPathTable], 1u);
  sigma_position = min(sigma_position, float(sigma_count - 1));
  float aspect = clamp(major.w / sigma_major, p.range.z, p.range.z + p.range.w * float(aspect_count - 1));
  float aspect_position = (aspect - p.range.z) / p.range.w;
  int i0 = min(int(sigma_position), sigma_count - 2), j0 = min(int(aspect_position), aspect_count - 2);
  float fi = sigma_position - float(i0), fj = aspect_position - float(j0);
  int cell_stride = direction_count * kBandGroups;
  int cell00 = (j0 * sigma_count + i0) * cell_stride;
  int cell10 = cell00 + cell_stride;
  int cell01 = cell00 + sigma_count * cell_stride;
  int cell11 = cell01 + cell_stride;
  float w00 = (1.0 - fi) * (1.0 - fj), w10 = fi * (1.0 - fj), w01 = (1.0 - fi) * fj, w11 = fi * fj;

  vec3 t = major.xyz;
  mat3 frame = mat3(t, cross(r, t), r);
  Cells cells = Cells(cell00, cell10, cell01, cell11, w00, w10, w01, w11);
  imageStore(out_color, pixel, vec4(albedo * tableIntegral(frame, cells, direction_count), 1.0));
}
