// Layouts and constants shared by C++ and GLSL: push constants, uniform blocks, bindings and
// G-buffer encodings. Only vec4/mat4/ivec4 members, so std140, std430 and C++ agree without padding
// rules. Included by C++ (src/render) and by every shader.
#ifndef ISD_SHARED_H
#define ISD_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace isd::shared {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
#define ISD_CONST(type, name, value) constexpr type name = value
#else
#define ISD_CONST(type, name, value) const type name = value
#endif

// Compute workgroup edge for full-screen passes (8x8 measured as good as any larger shape on
// lavapipe; see background §8).
ISD_CONST(int, kTileSize, 8);

// G-buffer: surface id 0 marks background.
// position image: xyz = world position, w = surface id (exact in float below 2^24)
// normal image:   xyz = unit world normal facing the viewer, w = material index
// albedo image:   rgb = linear base colour (factor x texture), a = metallic factor
ISD_CONST(int, kMirrorAll, 0);       // every surface is a perfect mirror tinted by its base colour
ISD_CONST(int, kMirrorMetallic, 1);  // metallic >= 0.5 mirrors, the rest diffuse (SH irradiance)

// Descriptor bindings of the G-buffer pass (set 0).
ISD_CONST(int, kBindingMaterials, 0);  // std430 buffer of GpuMaterial
ISD_CONST(int, kBindingTextures, 1);   // sampler2D array of base-colour textures

// Descriptor bindings of the shading pass (set 0).
ISD_CONST(int, kBindingShadeUniforms, 0);
ISD_CONST(int, kBindingGbufferPosition, 1);
ISD_CONST(int, kBindingGbufferNormal, 2);
ISD_CONST(int, kBindingGbufferAlbedo, 3);
ISD_CONST(int, kBindingEnvmap, 4);
ISD_CONST(int, kBindingShadeOutput, 5);
ISD_CONST(int, kBindingShadeLists, 6);  // PixelLists: mirror pixels are appended to list 0

// Pixel lists (compaction): one storage + indirect buffer holding kMaxPixelLists dispatch
// records, then kMaxPixelLists lists of W*H pixel indices (y * W + x) each:
//   uvec4 records[kMaxPixelLists]  (x = workgroups, y = z = 1 for vkCmdDispatchIndirect, w = count)
//   uint pixels[kMaxPixelLists * W * H]
// Appending pixel number n adds a workgroup when n is a multiple of kListGroupSize, so x is
// always ceil(count / kListGroupSize). List 0: mirror pixels (from the shading pass, read by the
// curvature pass); list kFirstPathList + path: the pixels of each adaptive ISD path;
// kResidualExactList: the residual pass's exactly mapped pixels.
ISD_CONST(int, kMaxPixelLists, 12);
ISD_CONST(int, kListGroupSize, 64);  // = kTileSize * kTileSize, the invocations of one workgroup
ISD_CONST(int, kMirrorList, 0);
ISD_CONST(int, kFirstPathList, 1);
// The residual pass's pixels whose taps its series cannot place (shaders/residual.comp); the
// adaptive paths' lists end before it.
ISD_CONST(int, kResidualExactList, 11);

// Descriptor bindings of the curvature pass (set 0).
ISD_CONST(int, kBindingCurvatureUniforms, 0);
ISD_CONST(int, kBindingCurvaturePosition, 1);
ISD_CONST(int, kBindingCurvatureNormal, 2);
ISD_CONST(int, kBindingCurvatureAlbedo, 3);
ISD_CONST(int, kBindingKernelAxis, 4);    // out: xyz = reflected direction r, w = sigma_major (rad)
ISD_CONST(int, kBindingKernelMajor, 5);   // out: xyz = major axis t (unit, orthogonal to r), w = sigma_minor
ISD_CONST(int, kBindingNormalDx, 6);      // out: xyz = dn/dx per pixel, w = 1 if the x difference was usable
ISD_CONST(int, kBindingNormalDy, 7);      // out: xyz = dn/dy per pixel, w = 1 if the y difference was usable
ISD_CONST(int, kBindingReflectionDx, 8);  // out: xyz = dr/dx (reflection Jacobian column), for textureGrad; w = adaptive path (-1: none)
ISD_CONST(int, kBindingReflectionDy, 9);  // out: xyz = dr/dy
ISD_CONST(int, kBindingCurvatureLists, 10);  // PixelLists: reads list 0, appends to path lists
ISD_CONST(int, kBindingCurvaturePaths, 11);  // std430 uint[]: adaptive path per (sigma, aspect) cell
// The 2x G-buffer of `--footprint 2x` (the frame's own G-buffer images when the scale is 1).
ISD_CONST(int, kBindingCurvatureFinePosition, 12);
ISD_CONST(int, kBindingCurvatureFineNormal, 13);
// out, 2x only, per fine pixel: its half-pixel kernel (xyz = centre, w = 1 on the frame pixel's
// surface, 0 off it) and its dr/dx, dr/dy per fine pixel, for the residual's four footprints.
ISD_CONST(int, kBindingCurvatureFineCentre, 14);
ISD_CONST(int, kBindingCurvatureFineDx, 15);
ISD_CONST(int, kBindingCurvatureFineDy, 16);

// Hard edges below the crease angle (curvature.comp): a step of the reflected direction to one
// neighbour (chord length, ~radians) larger than kHardEdgeMinStep and kHardEdgeStepRatio times
// both the step on the pixel's other side and the step beyond that neighbour is a jump of the
// normal field, not a bend, and that neighbour is left out of the difference.
ISD_CONST(float, kHardEdgeStepRatio, 8.0);
ISD_CONST(float, kHardEdgeMinStep, 0.25);

// Variance of the pixel filter in px^2: the unit box of plain supersampling has variance 1/12, so
// the footprint covariance is Sigma = kPixelFilterVariance J J^T (background §4.3).
ISD_CONST(float, kPixelFilterVariance, 1.0 / 12.0);
// A neighbour whose normal turns by more than 60 degrees is across a crease, not the same smooth
// surface, and is not used for a difference.
ISD_CONST(float, kCreaseCosine, 0.5);

// Descriptor bindings of the ISD pass (set 0).
ISD_CONST(int, kBindingIsdParams, 0);
ISD_CONST(int, kBindingIsdKernelAxis, 1);
ISD_CONST(int, kBindingIsdKernelMajor, 2);
ISD_CONST(int, kBindingIsdAlbedo, 3);
ISD_CONST(int, kBindingIsdDirections, 4);  // uniform texel buffer, rgba32f [D]: shared direction set, canonical kernel frame
ISD_CONST(int, kBindingIsdTable, 5);       // uniform texel buffer, rgba32f: weights, layout in IsdParams
ISD_CONST(int, kBindingIsdEnv, 6);         // std430 vec4[(L+1)^2]: windowed env SH, rgb
ISD_CONST(int, kBindingIsdOutput, 7);
ISD_CONST(int, kBindingIsdStats, 8);       // std430 uint[4]: pixels on each path (IsdPath)
ISD_CONST(int, kBindingIsdLists, 9);       // PixelLists: the pixels this dispatch shades

// What one ISD dispatch does (specialization constant 1 of isd.comp).
ISD_CONST(int, kIsdModePlain, 0);     // every mirror pixel: delta below the table, else full ISD
ISD_CONST(int, kIsdModeDelta, 1);     // adaptive: E_L(r)
ISD_CONST(int, kIsdModeCubature, 2);  // adaptive: 5-point cubature of E_L in the tangent plane
ISD_CONST(int, kIsdModeTable, 3);     // adaptive: ISD at this shader's degree (bands above dropped)

// Which path a mirror pixel took (index into the stats buffer).
ISD_CONST(int, kIsdPathDelta, 0);      // footprint below the table: E_L at r
ISD_CONST(int, kIsdPathTable, 1);      // inside the table
ISD_CONST(int, kIsdPathClampedTop, 2); // wider than the table: its widest entry
ISD_CONST(int, kIsdPathCount, 3);
// Adaptive path codes (sh::kPathDelta, sh::kPathCubature; checked in residual_pass.cpp), as the
// curvature pass writes them for the residual pass.
ISD_CONST(int, kAdaptivePathDelta, 0);
ISD_CONST(int, kAdaptivePathCubature, 1);

#ifdef __cplusplus
#define ISD_STRUCT(name) struct name
#else
#define ISD_STRUCT(name) struct name
#endif

// One glTF material as the G-buffer pass reads it.
ISD_STRUCT(GpuMaterial) {
  vec4 base_color;         // baseColorFactor, linear
  vec4 metallic_roughness; // x = metallic, y = roughness, z = texture index or -1, w unused
};

// G-buffer pass push constants (80 bytes of the 128 guaranteed).
ISD_STRUCT(GbufferPush) {
  mat4 view_projection;  // world -> clip, reverse-Z infinite far plane, row 0 at the top
  vec4 jitter_ndc;       // xy: sub-pixel offset in NDC added to clip xy (SSAA), zw unused
};

// Shading pass uniforms: the camera ray of pixel (x, y) is
//   normalize(forward + ((2(x+0.5)/W - 1) * right_scaled) + ((1 - 2(y+0.5)/H) * up_scaled))
// with right_scaled = r tan(fov/2) W/H and up_scaled = u tan(fov/2) (docs/conventions.md).
ISD_STRUCT(ShadeUniforms) {
  vec4 eye;            // xyz
  vec4 forward;        // xyz
  vec4 right_scaled;   // xyz
  vec4 up_scaled;      // xyz
  ivec4 size_mode;     // x = width, y = height, z = mirror mode (kMirrorAll / kMirrorMetallic)
  vec4 irradiance_sh[9];  // rgb: band 0-2 SH of the envmap convolved with the clamped cosine / pi
};

// ISD pass parameters. Table weights hold pi_l lambda_l^m (window already in the env
// coefficients) for band l and direction m at grid cell (sigma index i, aspect index j), four
// bands to a vec4 (G = (lmax + 4) / 4 groups, zero beyond lmax):
//   weights[((j * sigma_count + i) * direction_count + m) * G + l / 4][l % 4]
// with log(sigma_major) = log_sigma_min + i * log_sigma_step and
// aspect = sigma_minor / sigma_major = aspect_min + j * aspect_step.
ISD_STRUCT(IsdParams) {
  ivec4 grid;   // x = sigma_count, y = aspect_count, w = lmax, z = direction_count D:
                // 2 floor(L/2) + 1 mirror pairs (sh/mirror_pairs.h), or 2L+1
  vec4 range;   // x = log_sigma_min, y = log_sigma_step, z = aspect_min, w = aspect_step
  ivec4 size;   // x = width, y = height, z = the pixel list this dispatch reads
};

// Curvature pass push constants: the adaptive path table (sh::AdaptivePathTable) it classifies
// each mirror pixel's kernel with.
ISD_STRUCT(CurvaturePush) {
  ivec4 paths;      // x = 1: append each pixel to list kFirstPathList + path; y = sigma cells, z = aspect cells;
                    // w = footprint scale: 1 (the frame's G-buffer) or 2 (a 2x G-buffer, four samples per pixel)
  vec4 path_grid;   // x = ln sigma_min, y = ln sigma step (cell i: [min + i step, min + (i+1) step))
  ivec4 outputs;    // x = 1: write the 2x half-pixel kernels (kBindingCurvatureFineCentre..Dy) for the residual
};

// Cube-map baseline pass (set 0): textureGrad with the analytic reflection derivatives.
ISD_CONST(int, kBindingCubeReflection, 0);  // kernel axis image (r, and zero for non-mirror pixels)
ISD_CONST(int, kBindingCubeDx, 1);
ISD_CONST(int, kBindingCubeDy, 2);
ISD_CONST(int, kBindingCubeAlbedo, 3);
ISD_CONST(int, kBindingCubeMap, 4);
ISD_CONST(int, kBindingCubeOutput, 5);
ISD_CONST(int, kBindingCubeLists, 6);  // PixelLists: the mirror pixels (list 0)

ISD_STRUCT(CubemapPush) {
  ivec4 size;  // x, y = the frame's width and height (the mirror list's pixel indices)
};

// Residual pass (the full-frequency hybrid's high frequencies, set 0).
ISD_CONST(int, kBindingResidualReflection, 0);  // kernel axis image (r; zero for non-mirror pixels)
ISD_CONST(int, kBindingResidualDx, 1);          // dr/dx
ISD_CONST(int, kBindingResidualDy, 2);          // dr/dy
ISD_CONST(int, kBindingResidualAlbedo, 3);
ISD_CONST(int, kBindingResidualMap, 4);         // sampler2D: E - E_L, equirect, mip-mapped
ISD_CONST(int, kBindingResidualOutput, 5);      // read-write: the ISD result, residual added
ISD_CONST(int, kBindingResidualFineCentre, 6);  // 2x: the curvature pass's half-pixel kernels
ISD_CONST(int, kBindingResidualFineDx, 7);
ISD_CONST(int, kBindingResidualFineDy, 8);
ISD_CONST(int, kBindingResidualLists, 9);      // PixelLists: the mirror pixels (list 0)

// The residual map's alpha (render/residual_detail.h): a detail level k >= 0, or this for bright
// detail (a light inside a texel), which the pass samples closer than a texel.
ISD_CONST(int, kResidualBrightDetail, -1);

ISD_STRUCT(ResidualPush) {
  // x = angle of one level-0 texel row, pi / height (radians); y = the last mip level;
  // z, w = level 0's width and height (texels)
  vec4 map;
  // x = footprint scale: 1, the pixel's parallelogram; 2, its four half-pixel ones; y = 1: every
  // pixel to the exact-tap pipeline (shaders/residual.comp; for checking the series);
  // z, w = the frame's width and height (the mirror list's pixel indices)
  ivec4 footprint;
  // x = 1: footprints on the adaptive delta and cubature paths take E itself through the taps
  // (layer 1 of the map) and are written, not added to: their ISD passes do not run
  ivec4 paths;
};

// Tonemap and FXAA passes (set 0).
ISD_CONST(int, kBindingTonemapInput, 0);   // linear HDR, storage image
ISD_CONST(int, kBindingTonemapOutput, 1);  // display-encoded rgb, a = luma of the display rgb
ISD_CONST(int, kBindingFxaaInput, 0);      // sampler2D of the tonemap output (bilinear, clamp)
ISD_CONST(int, kBindingFxaaOutput, 1);     // display-encoded rgb

ISD_STRUCT(TonemapPush) {
  vec4 exposure;  // x = exposure
};

// FXAA 3.11 quality path knobs (background §6; defaults of preset 12).
ISD_STRUCT(FxaaPush) {
  vec4 knobs;   // x = subpix, y = edge_threshold, z = edge_threshold_min
  ivec4 shape;  // x = width, y = height, z = preset (12 or 39)
};

// Shading pass push constants: one sub-pixel sample of a pixel (SSAA records N x N of them in one
// command buffer, so per-sample values cannot live in the uniform buffer).
ISD_STRUCT(ShadePush) {
  vec4 jitter_pixels;  // xy: offset of this sample from the pixel centre, in pixels
  vec4 accumulate;     // x: weight of this sample; y: 1 adds to the output, 0 overwrites it;
                       // z: 1 lists mirror pixels (list 0) and leaves them to a later pass
};

// The FMA-throughput shader (shaders/fma_peak.comp, `isd fma-peak --vulkan`): per invocation,
// kFmaShaderChains chains x_c <- kFmaShaderA x_c + kFmaShaderB from x_c = c / kFmaShaderChains.
ISD_CONST(int, kBindingFmaShaderSums, 0);  // std430 float per invocation: the sum of its chains
ISD_CONST(int, kFmaShaderGroupSize, 64);
ISD_CONST(int, kFmaShaderChains, 8);   // written out as x0..x7 in the shader
ISD_CONST(int, kFmaShaderUnroll, 32);  // steps per loop iteration; steps are a multiple of it
ISD_CONST(float, kFmaShaderA, 1.0 - 1.0 / 1024.0);
ISD_CONST(float, kFmaShaderB, 2.0 / 1024.0);  // fixed point 2
ISD_STRUCT(FmaShaderPush) {
  ivec4 steps;  // x = steps per chain (within llvmpipe's 65535 loop back-edges per invocation)
};

#ifdef __cplusplus
}  // namespace isd::shared
#endif
#undef ISD_STRUCT
#endif  // ISD_SHARED_H
