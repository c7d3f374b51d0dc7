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
  vec4 jitter_pixels;  // xy: sub-pixel offset of this sample in pixels (0 for the pixel centre)
  ivec4 size_mode;     // x = width, y = height, z = mirror mode (kMirrorAll / kMirrorMetallic)
  vec4 irradiance_sh[9];  // rgb: band 0-2 SH of the envmap convolved with the clamped cosine / pi
};

#ifdef __cplusplus
}  // namespace isd::shared
#endif
#undef ISD_STRUCT
#endif  // ISD_SHARED_H
