#version 460
#extension GL_GOOGLE_include_directive : require
// Geometry pass: writes world position + surface id, viewer-facing normal + material, and the
// linear base colour + metallic factor (layouts in shared.h).
#include "shared.h"

layout(constant_id = 0) const int kTextureCount = 1;

layout(std430, set = 0, binding = kBindingMaterials) readonly buffer Materials { GpuMaterial materials[]; };
layout(set = 0, binding = kBindingTextures) uniform sampler2D textures[kTextureCount];
layout(push_constant) uniform Push { GbufferPush push; };

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) flat in uint in_material;
layout(location = 4) flat in uint in_surface;

layout(location = 0) out vec4 out_position;
layout(location = 1) out vec4 out_normal;
layout(location = 2) out vec4 out_albedo;

void main() {
  GpuMaterial material = materials[in_material];
  vec4 base = material.base_color;
  int texture_index = int(material.metallic_roughness.z);
  // Draws are issued per material, so the texture index is dynamically uniform.
  if (texture_index >= 0) base *= texture(textures[texture_index], in_uv);

  // A back face (drawn only for double-sided materials) shows its normal flipped towards the viewer.
  vec3 normal = normalize(in_normal);
  if (!gl_FrontFacing) normal = -normal;

  out_position = vec4(in_position, float(in_surface));
  out_normal = vec4(normal, float(in_material));
  out_albedo = vec4(base.rgb, material.metallic_roughness.x);
}
