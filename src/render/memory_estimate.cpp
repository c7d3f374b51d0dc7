#include "render/memory_estimate.h"

#include <string>

#include "gpu/memory_budget.h"

namespace isd::render {
namespace {

constexpr uint64_t kRgba32f = 16;  // bytes per texel of the float RGBA images every pass uses

}  // namespace

uint64_t estimateRendererDeviceBytes(const scene::Scene& scene, const ImageRGB& envmap, const RenderSettings& settings) {
  const uint64_t pixels = static_cast<uint64_t>(settings.width) * static_cast<uint64_t>(settings.height);
  // Output + position/normal/albedo + depth, and the host-visible read-back of the output.
  uint64_t per_pixel = kRgba32f + 3 * kRgba32f + 4 + kRgba32f;
  if (settings.isd || settings.cubemap) per_pixel += 6 * kRgba32f;  // the curvature pass's images
  if (settings.fxaa) per_pixel += 2 * kRgba32f;                     // display + FXAA output
  if (settings.footprint_scale == 2 && (settings.isd || settings.cubemap))
    per_pixel += 4 * (3 * kRgba32f + 4);                            // the 2x G-buffer of --footprint 2x
  if (settings.footprint_scale == 2 && settings.isd && settings.residual)
    per_pixel += 4 * 3 * kRgba32f;                                  // its half-pixel kernels, for the residual
  per_pixel += 4 * shared::kMaxPixelLists;                          // the compaction lists
  uint64_t bytes = pixels * per_pixel;

  // Uploaded data exists twice while it is copied: the device copy and its staging buffer.
  uint64_t uploaded = scene.vertices.size() * sizeof(scene::Vertex) + scene.indices.size() * sizeof(uint32_t);
  for (const scene::Texture& texture : scene.textures)
    uploaded += static_cast<uint64_t>(texture.width) * texture.height * 4 * 4 / 3;  // RGBA8 with mips
  uploaded += static_cast<uint64_t>(envmap.width) * envmap.height * kRgba32f * 4 / 3;  // with mips
  if (settings.isd) uploaded += settings.isd->table.weights.size() * sizeof(float);
  for (const std::optional<IsdSetup>& bucket : settings.isd_buckets)
    if (bucket) uploaded += bucket->table.weights.size() * sizeof(float);
  if (settings.cubemap)
    for (const std::vector<float>& level : settings.cubemap->levels) uploaded += level.size() * sizeof(float);
  if (settings.residual)  // both layers, every level: E - E_L and E (render/residual_pass.h)
    for (const auto* layer : {&settings.residual->levels, &settings.residual->envmap_levels})
      for (const std::vector<float>& level : *layer) uploaded += level.size() * sizeof(float);
  return bytes + 2 * uploaded;
}

void checkRendererFitsDevice(const gpu::Context& context, const scene::Scene& scene, const ImageRGB& envmap,
                             const RenderSettings& settings) {
  gpu::checkDeviceMemoryFits(context, estimateRendererDeviceBytes(scene, envmap, settings),
                             "rendering " + std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                                 " ('" + scene.source + "')");
}

}  // namespace isd::render
