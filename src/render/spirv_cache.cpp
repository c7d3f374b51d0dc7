#include "render/spirv_cache.h"

#include <cstring>
#include <fstream>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_bytes.h"
#include "sh/decomposition_table.h"

namespace isd::render {
namespace {

constexpr char kMagic[8] = {'I', 'S', 'D', 'S', 'P', 'I', 'R', 'V'};
constexpr uint32_t kVersion = 1;
constexpr uint32_t kSpirvMagic = 0x07230203u;
constexpr size_t kHeaderBytes = sizeof kMagic + 4 + 4 + 8;
// Generated ISD shaders are well under 1 MiB; a bigger file is not one of ours.
constexpr uint64_t kMaxCacheFileBytes = 64ull << 20;

template <typename T>
void put(std::vector<uint8_t>& bytes, const T& value) {
  const auto* p = reinterpret_cast<const uint8_t*>(&value);
  bytes.insert(bytes.end(), p, p + sizeof(T));
}

template <typename T>
T get(const std::vector<uint8_t>& bytes, size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

}  // namespace

std::vector<uint8_t> sealSpirv(uint64_t key, const std::vector<uint32_t>& spirv) {
  std::vector<uint8_t> bytes;
  bytes.reserve(kHeaderBytes + spirv.size() * 4 + 8);
  for (char c : kMagic) bytes.push_back(static_cast<uint8_t>(c));
  put(bytes, kVersion);
  put(bytes, static_cast<uint32_t>(spirv.size()));
  put(bytes, key);
  for (uint32_t word : spirv) put(bytes, word);
  put(bytes, sh::fnv1a64(bytes.data(), bytes.size()));
  return bytes;
}

std::optional<std::vector<uint32_t>> unsealSpirv(const std::vector<uint8_t>& bytes, uint64_t key) {
  if (bytes.size() < kHeaderBytes + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return std::nullopt;
  const size_t body = bytes.size() - 8;
  if (get<uint64_t>(bytes, body) != sh::fnv1a64(bytes.data(), body)) return std::nullopt;
  if (get<uint32_t>(bytes, 8) != kVersion || get<uint64_t>(bytes, 16) != key) return std::nullopt;
  const uint64_t words = get<uint32_t>(bytes, 12);
  if (words < 5 || body - kHeaderBytes != words * 4) return std::nullopt;  // 5: the SPIR-V header
  std::vector<uint32_t> spirv(words);
  std::memcpy(spirv.data(), bytes.data() + kHeaderBytes, words * 4);
  if (spirv[0] != kSpirvMagic) return std::nullopt;
  return spirv;
}

std::optional<std::vector<uint32_t>> readSpirvCache(const std::filesystem::path& path, uint64_t key) {
  try {
    return unsealSpirv(io::readFileBytes(path, kMaxCacheFileBytes, ExitCode::kFileAccess), key);
  } catch (const Error&) {
    return std::nullopt;
  }
}

bool writeSpirvCache(const std::filesystem::path& path, uint64_t key, const std::vector<uint32_t>& spirv) {
  return io::writeBytesAtomically(path, sealSpirv(key, spirv));
}

}  // namespace isd::render
