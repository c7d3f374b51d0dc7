#include "scene/glb_container.h"

#include <cstring>

#include "core/error.h"

namespace isd::scene {
namespace {

constexpr uint32_t kJsonChunkType = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunkType = 0x004E4942;   // "BIN\0"
constexpr size_t kHeaderBytes = 12;
constexpr size_t kChunkHeaderBytes = 8;

uint32_t readU32(std::span<const uint8_t> bytes, size_t offset) {
  return uint32_t{bytes[offset]} | uint32_t{bytes[offset + 1]} << 8 |
         uint32_t{bytes[offset + 2]} << 16 | uint32_t{bytes[offset + 3]} << 24;
}

[[noreturn]] void badGlb(const std::string& source, const std::string& why) {
  throw Error(ExitCode::kBadScene, "'" + source + "' is not a valid GLB file: " + why);
}

}  // namespace

bool hasGlbMagic(std::span<const uint8_t> bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

GltfContainer splitGltfContainer(std::span<const uint8_t> bytes, const std::string& source) {
  GltfContainer container;
  if (!hasGlbMagic(bytes)) {
    container.json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return container;
  }
  container.is_glb = true;
  const std::string file_size = std::to_string(bytes.size()) + " bytes";
  if (bytes.size() < kHeaderBytes + kChunkHeaderBytes)
    badGlb(source, "truncated: the file has only " + file_size + ", less than a GLB header");
  const uint32_t version = readU32(bytes, 4);
  if (version != 2) badGlb(source, "GLB version " + std::to_string(version) + " (only 2 is supported)");
  const uint64_t length = readU32(bytes, 8);
  if (length > bytes.size())
    badGlb(source, "truncated: the header declares " + std::to_string(length) +
                       " bytes but the file has " + file_size);
  if (length < bytes.size())
    container.warnings.push_back("'" + source + "': " + std::to_string(bytes.size() - length) +
                                 " bytes after the declared GLB length are ignored");
  if (length < kHeaderBytes + kChunkHeaderBytes)
    badGlb(source, "declared length " + std::to_string(length) + " is shorter than a GLB header");
  container.glb = bytes.subspan(0, length);

  const uint64_t json_length = readU32(bytes, 12);
  if (readU32(bytes, 16) != kJsonChunkType) badGlb(source, "the first chunk is not JSON");
  if (json_length == 0) badGlb(source, "the JSON chunk is empty");
  if (kHeaderBytes + kChunkHeaderBytes + json_length > length)
    badGlb(source, "truncated: the JSON chunk needs " + std::to_string(json_length) +
                       " bytes but only " + std::to_string(length - 20) + " remain");
  container.json = std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, json_length);

  const uint64_t bin_header = kHeaderBytes + kChunkHeaderBytes + json_length;
  if (bin_header == length) return container;  // no BIN chunk
  if (json_length % 4 != 0) badGlb(source, "the JSON chunk is not padded to a multiple of 4 bytes");
  if (bin_header + kChunkHeaderBytes > length)
    badGlb(source, "truncated: " + std::to_string(length - bin_header) +
                       " stray bytes where the BIN chunk header should be");
  const uint64_t bin_length = readU32(bytes, bin_header);
  const uint32_t bin_type = readU32(bytes, bin_header + 4);
  if (bin_type != kBinChunkType) badGlb(source, "the second chunk is not BIN");
  if (bin_header + kChunkHeaderBytes + bin_length > length)
    badGlb(source, "truncated: the BIN chunk needs " + std::to_string(bin_length) + " bytes but only " +
                       std::to_string(length - bin_header - kChunkHeaderBytes) + " remain");
  if (bin_length % 4 != 0) badGlb(source, "the BIN chunk is not padded to a multiple of 4 bytes");
  container.bin = bytes.subspan(bin_header + kChunkHeaderBytes, bin_length);
  return container;
}

}  // namespace isd::scene
