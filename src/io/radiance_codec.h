// Radiance RGBE (.hdr) decoding from memory. The header is parsed here (so that the size limit is
// enforced before decoding allocates anything); the pixel data is decoded by stb_image.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/image.h"

namespace isd::io {

// "#?RADIANCE" or "#?RGBE" at the start of the file.
bool hasRadianceMagic(std::span<const uint8_t> bytes);

// Throws isd::Error(kBadEnvmap) naming `source` for a malformed header, an unsupported layout
// (only the standard "-Y H +X W", row 0 at the top), a bad size, or corrupt pixel data.
ImageRGB decodeRadiance(std::span<const uint8_t> bytes, const std::string& source);

}  // namespace isd::io
