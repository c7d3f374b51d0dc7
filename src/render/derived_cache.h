// The disk cache of derived data that depends only on its inputs (docs/method.md "Caches"): the
// envmap's SH coefficients with their E_L image, the band-energy spectrum for --lmax auto, baked
// cube maps and the hybrid's residual image, each keyed by a hash of the envmap's texels and every parameter that shapes
// it. Blobs carry a magic, a format version, their kind and an FNV-1a checksum of the payload,
// and are written atomically (temporary file + rename): a truncated, corrupt or stale file reads
// as a miss and is rebuilt. Decomposition tables and generated SPIR-V have caches of their own
// (isd_table.cpp, isd_shader_source.cpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/image.h"
#include "render/band_limited_env.h"
#include "render/cubemap_pass.h"

namespace isd::render {

// Content key of an envmap: FNV-1a of its size and texels.
uint64_t envmapKey(const ImageRGB& envmap);

// What a cached step did, for the log: "reused FILE" or "built in X ms (cached to FILE)".
struct CacheReport {
  bool reused = false;
  double ms = 0;  // time of the step, including the cache read or write
  std::string text;
};

// makeBandLimitedEnv through the cache (coefficients and E_L image together).
BandLimitedEnv cachedBandLimitedEnv(const ImageRGB& envmap, uint64_t key, int lmax, sh::Window window,
                                    CacheReport* report);

// Per-band energy sum_k |e_l^k|^2 for l = 0..lmax, and the total energy (integral of the square
// by texel solid angles), of the luminance of the tonemapped envmap 1 - exp(-E): in linear HDR a
// small sun holds most of E^2 above any usable degree (the default sky keeps 14% of it at L = 30,
// every shared envmap less than half), so linear energy would pin every map to the cap. Through
// the cache.
struct EnvSpectrum {
  std::vector<double> band_energy;
  double total_energy = 0;
};
EnvSpectrum cachedSpectrum(const ImageRGB& envmap, uint64_t key, int lmax, CacheReport* report);

// An image derived from the envmap (the hybrid's residual E - E_L), through the cache under
// `what` (e.g. "residual_sh15hann").
ImageRGB cachedImage(uint64_t key, const std::string& what, const std::function<ImageRGB()>& build,
                     CacheReport* report);

// bakeCube through the cache; `what` names the radiance source in the key (e.g. "sh15hann", "full").
CubeFaces cachedCube(uint64_t key, const std::string& what, int size,
                     const std::function<glm::vec3(glm::vec3)>& radiance, CacheReport* report);

// The blob format itself (exposed for tests).
bool writeCacheBlob(const std::filesystem::path& path, const std::string& kind, const std::vector<uint8_t>& payload);
std::optional<std::vector<uint8_t>> readCacheBlob(const std::filesystem::path& path, const std::string& kind);

}  // namespace isd::render
