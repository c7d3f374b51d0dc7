// The device memory a Renderer will allocate for a (scene, envmap, settings), estimated from the
// sizes of its images and buffers before any of them exists, so that a request beyond the
// device's budget (gpu/memory_budget.h) fails up front with one clear message (kDeviceLimit)
// rather than half-way through construction. It counts the large items only (per-pixel images,
// read-back, scene and envmap with their upload staging, tables, cube map); small uniform buffers
// and alignment are covered by the per-allocation check in gpu::Context::allocateMemory.
#pragma once

#include <cstdint>

#include "core/image.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace isd::render {

uint64_t estimateRendererDeviceBytes(const scene::Scene& scene, const ImageRGB& envmap, const RenderSettings& settings);

// Throws isd::Error(kDeviceLimit) when the estimate does not fit the device's budget.
void checkRendererFitsDevice(const gpu::Context& context, const scene::Scene& scene, const ImageRGB& envmap,
                             const RenderSettings& settings);

}  // namespace isd::render
