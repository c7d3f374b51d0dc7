// The on-disk cache of generated SPIR-V: one file per source hash, in a sealed container so that
// a truncated, corrupt or foreign file is recognised and rebuilt instead of being handed to
// vkCreateShaderModule (a truncated-but-aligned SPIR-V file still starts with the SPIR-V magic).
//
// File: char magic[8] = "ISDSPIRV"; uint32 version = 1; uint32 word_count; uint64 key (the source
// hash the file name also carries); word_count SPIR-V words; uint64 FNV-1a-64 of everything
// before it. Little-endian. Written with io::writeFileAtomically (unique temp file + rename), so
// concurrent processes never interleave their writes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace isd::render {

// nullopt when the file is missing, unreadable, too large, or fails any check above.
std::optional<std::vector<uint32_t>> readSpirvCache(const std::filesystem::path& path, uint64_t key);

// False (nothing left behind) when the file cannot be written.
bool writeSpirvCache(const std::filesystem::path& path, uint64_t key, const std::vector<uint32_t>& spirv);

// The container bytes (exposed for tests that corrupt specific fields).
std::vector<uint8_t> sealSpirv(uint64_t key, const std::vector<uint32_t>& spirv);
std::optional<std::vector<uint32_t>> unsealSpirv(const std::vector<uint8_t>& bytes, uint64_t key);

}  // namespace isd::render
