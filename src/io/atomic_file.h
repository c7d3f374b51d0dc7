// Writing an output file so that readers only ever see the old file or the complete new one: the
// data goes to a temporary file in the same folder (same file system, so rename is atomic), which
// replaces the target only once it is fully written. A failed or abandoned write leaves no file.
#pragma once

#include <filesystem>
#include <cstdint>
#include <functional>
#include <vector>

namespace isd::io {

// Creates the parent folders, calls `write_to(temp_path)`, then renames temp_path to `path`.
// On any failure (including an exception from `write_to`) the temporary file is removed and
// isd::Error(kFileAccess) naming `path` is thrown; an isd::Error from `write_to` keeps its code
// and its message, with temp_path replaced by `path`.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& temp_path)>& write_to);

// Fails now, as writeFileAtomically would later, if `path` cannot be written: for a command to
// check its outputs before minutes of work rather than after. Creates the parent folders and
// leaves no file behind; isd::Error(kFileAccess) naming `path` and the reason.
void checkWritable(const std::filesystem::path& path);

// `bytes` to `path` through writeFileAtomically; false instead of an exception on failure (for
// caches, where a write that fails only costs the next run a rebuild).
bool writeBytesAtomically(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

}  // namespace isd::io
