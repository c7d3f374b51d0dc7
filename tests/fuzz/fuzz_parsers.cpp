#include "fuzz/fuzz_parsers.h"

#include <filesystem>
#include <stdexcept>

#include "core/error.h"
#include "fuzz/fuzz_table_params.h"
#include "io/exr_codec.h"
#include "io/radiance_codec.h"
#include "scene/gltf_loader.h"
#include "sh/decomposition_table.h"
#include "sh_cli/coeffs_json.h"

namespace isd::fuzz {
namespace {

// External URIs resolve inside an empty folder, so a fuzzed document can name files but never
// reach any: the loader's path checks run, and a missing buffer is a clean kFileAccess.
const std::filesystem::path& emptySceneFolder() {
  static const std::filesystem::path folder = [] {
    std::filesystem::path path = std::filesystem::temp_directory_path() / "isd-fuzz-empty-scene-folder";
    std::filesystem::create_directories(path);
    return path;
  }();
  return folder;
}

void parseTableCache(std::span<const uint8_t> bytes) {
  const std::vector<uint8_t> as_is(bytes.begin(), bytes.end());
  (void)sh::deserializeTable(as_is, fuzzTableParams());
  // Random mutations almost never keep the trailing checksum valid; a second pass with the
  // checksum recomputed lets them reach the field checks behind it.
  if (as_is.size() >= sizeof(uint64_t)) {
    std::vector<uint8_t> resealed = as_is;
    const size_t body = resealed.size() - sizeof(uint64_t);
    const uint64_t checksum = sh::fnv1a64(resealed.data(), body);
    for (size_t i = 0; i < sizeof checksum; ++i) resealed[body + i] = static_cast<uint8_t>(checksum >> (8 * i));
    (void)sh::deserializeTable(resealed, fuzzTableParams());
  }
}

}  // namespace

const std::vector<std::string>& targetNames() {
  static const std::vector<std::string> names = {"gltf", "glb", "exr", "hdr", "sh_coeffs", "table_cache"};
  return names;
}

void parseAs(const std::string& target, std::span<const uint8_t> bytes) {
  if (target == "gltf" || target == "glb") {
    (void)scene::loadGltfFromMemory(bytes, emptySceneFolder(), "fuzz." + target);
  } else if (target == "exr") {
    (void)io::decodeExr(bytes, "fuzz.exr");
  } else if (target == "hdr") {
    (void)io::decodeRadiance(bytes, "fuzz.hdr");
  } else if (target == "sh_coeffs") {
    (void)sh_cli::coefficientsFromJson(std::string(bytes.begin(), bytes.end()), "fuzz.json");
  } else if (target == "table_cache") {
    parseTableCache(bytes);
  } else {
    throw std::invalid_argument("unknown fuzz target '" + target + "'");
  }
}

}  // namespace isd::fuzz
