// Writing the renderer's outputs: linear HDR as OpenEXR (float RGB, ZIP) and a display PNG through
// the one fixed tonemap (core/tonemap.h). Both writes are atomic (io/atomic_file.h): a failure
// never leaves a partial file, and parent folders are created. Errors: isd::Error(kFileAccess)
// naming the path; an empty image or one whose texel count does not match its size is kInternal.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/image.h"

namespace isd::io {

void writeExr(const std::filesystem::path& path, const ImageRGB& image);
void writePng(const std::filesystem::path& path, const ImageRGB& image, float exposure);
// Display-encoded 8-bit RGB bytes (row 0 at the top) as they are, e.g. what a window showed.
void writePngSrgb8(const std::filesystem::path& path, int width, int height, const std::vector<uint8_t>& rgb);

// Reads an EXR exactly as stored (no clamping, unlike loadEnvmap); used by tests to read outputs
// back. Same errors as loadEnvmap.
ImageRGB readExr(const std::filesystem::path& path);

}  // namespace isd::io
