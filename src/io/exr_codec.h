// OpenEXR decoding from memory and encoding to a file, behind a small API so that OpenEXR's
// headers and exceptions stay inside src/io.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "core/image.h"

namespace isd::io {

bool hasExrMagic(std::span<const uint8_t> bytes);

// Decodes the first part of an EXR held in `bytes`: R,G,B (missing ones are 0) or Y as grey, any
// pixel type, converted to float. Values are returned as stored (no clamping). Throws
// isd::Error(kBadEnvmap) naming `source` for corrupt data, no colour channel or a bad size.
ImageRGB decodeExr(std::span<const uint8_t> bytes, const std::string& source);

// Writes float R,G,B with ZIP compression straight to `path` (the caller makes it atomic).
// Throws isd::Error(kFileAccess) naming `path` on failure.
void encodeExrFile(const std::filesystem::path& path, const ImageRGB& image);

}  // namespace isd::io
