// The built-in default environment: a 2:1 lat-long linear-HDR map (docs/conventions.md mapping)
// made by code. It is deliberately hard to antialias in reflections:
//   - a sky gradient (horizon ~1.2, zenith ~0.5) over a dark ground (~0.03);
//   - a small sun, 2 degrees across, ~1000x brighter than the sky around it;
//   - a black/white checker band just above the horizon (contrast ~300:1, 7.5 degree checks);
//   - bright rectangular "windows" with dark mullions and a thin overhead light strip.
// Deterministic: the same width always gives the same bytes.
#pragma once

#include <glm/glm.hpp>

#include "core/image.h"

namespace isd::content {

// `width` must be even and in [16, 16384]; height is width / 2. Throws isd::Error(kUsage) otherwise.
ImageRGB makeDefaultEnvmap(int width = 1024);

// Where the sun is: elevation 38 degrees, behind and to the right of the default camera (which
// looks down -Z), so the mirror spheres show it.
glm::vec3 defaultSunDirection();
constexpr float kDefaultSunAngularRadiusDegrees = 1.0f;
constexpr float kDefaultSunRadiance = 1000.0f;  // per channel, before its slight warm tint

// The radiance the map is built from, for a unit world direction (tests compare against it).
glm::vec3 defaultEnvironmentRadiance(const glm::vec3& direction);

}  // namespace isd::content
