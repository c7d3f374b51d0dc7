// Reading a whole input file into memory with one clear error when it is missing, not a regular
// file, unreadable or larger than the caller allows. Format readers then work on bytes, so the
// "missing/unreadable" class of error (kFileAccess) is decided in exactly one place.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/error.h"

namespace isd::io {

// Throws isd::Error(kFileAccess) naming `path` when it cannot be read, and `too_large_code` when
// the file is bigger than `max_bytes` (checked before anything is allocated).
std::vector<uint8_t> readFileBytes(const std::filesystem::path& path, uint64_t max_bytes,
                                   ExitCode too_large_code);

}  // namespace isd::io
