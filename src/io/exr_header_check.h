// A structural walk over an OpenEXR file's header(s) before OpenEXR parses them: every attribute
// (name, type, int32 size, value) must fit inside the bytes actually present. OpenEXR 3.1 sizes an
// attribute's buffer from its declared size before reading it, so a 33-byte file declaring a
// 1.8 GB attribute made it allocate and fill 1.8 GB (found by fuzz_exr; ~1 s per input). Refusing
// such files here bounds every header allocation by the file size.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace isd::io {

// Throws isd::Error(kBadEnvmap) naming `source` when a header runs past the end of the file, an
// attribute's declared size is negative or larger than what remains, or a name is too long.
void checkExrHeaderFits(std::span<const uint8_t> bytes, const std::string& source);

}  // namespace isd::io
