// Loading equirectangular (lat-long) HDR environment maps: OpenEXR (every compression OpenEXR
// reads, DWAB included; half/float/uint channels; R,G,B, or Y-only as grey: luminance/chroma
// files are read as their Y; the first part of a multi-part file) and Radiance .hdr (32-bit RGBE,
// flat or new-style RLE scanlines, "-Y H +X W" layout). The format is chosen from the file's first
// bytes, not its extension.
//
// On load, negative and non-finite components are set to 0 (docs/conventions.md); the number of
// texels that had at least one such component is reported.
//
// Errors (isd::Error, message names the file):
//   kFileAccess  missing, not a regular file, unreadable;
//   kBadEnvmap   neither EXR nor Radiance, corrupt or truncated data, no colour channel, a zero
//                size, or a size beyond the limits below (checked from the header, before any
//                pixel memory is allocated).
// A map whose aspect is not 2:1 still loads; a warning is printed to stderr and kept in the report.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/image.h"

namespace isd::io {

// Limits on what we agree to decode. 16384 wide is 4x the largest commonly shipped lat-long map
// (16k x 8k); 2^27 texels is a 16384 x 8192 map (1.5 GiB as float RGB), the most we allocate.
constexpr int kMaxEnvmapSide = 16384;
constexpr uint64_t kMaxEnvmapTexels = uint64_t{1} << 27;
// The file read is bounded too: the largest allowed map stored uncompressed as float RGB is
// 1.5 GiB, so a bigger file cannot hold a map within the limits.
constexpr uint64_t kMaxEnvmapFileBytes = uint64_t{2} << 30;

struct EnvLoadReport {
  size_t clamped_texels = 0;          // texels with a negative or non-finite component
  std::vector<std::string> warnings;  // e.g. aspect is not 2:1 (also printed to stderr)
};

ImageRGB loadEnvmap(const std::filesystem::path& path, EnvLoadReport* report = nullptr);

// Sets negative and non-finite components to 0; returns how many texels had one.
size_t clampNegativeAndNonFinite(ImageRGB& image);

// Throws kBadEnvmap naming `source` when width x height is zero, negative or beyond the limits.
void checkEnvmapSize(int64_t width, int64_t height, const std::string& source);

}  // namespace isd::io
