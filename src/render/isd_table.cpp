#include "render/isd_table.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>

#include "core/cache_dir.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_bytes.h"
#include "sh/decomposition_table.h"

namespace isd::render {
namespace {

// A table at L = 40 is ~55 MB; anything much bigger in the cache folder is not one of ours.
constexpr uint64_t kMaxTableCacheBytes = 256ull << 20;

std::vector<uint8_t> readBytes(const std::filesystem::path& path) {
  try {
    return io::readFileBytes(path, kMaxTableCacheBytes, ExitCode::kFileAccess);
  } catch (const Error&) {
    return {};  // unreadable or oversized: treated as corrupt, rebuilt
  }
}

}  // namespace

IsdSetup makeIsdSetup(int lmax, const sh::ShCoefficientsRGB& env, IsdVariant variant, sh::DirectionUsage usage,
                      IsdTableTiming* timing) {
  auto start = std::chrono::steady_clock::now();
  sh::DecompositionTableParams params;
  params.lmax = lmax;
  params.usage = usage;
  const std::filesystem::path cache_dir = cacheDirectory();
  const std::filesystem::path cache_file =
      cache_dir / ("table_L" + std::to_string(lmax) + "_" + std::to_string(params.sigma_count) + "x" +
                   std::to_string(params.aspect_count) + "_" + sh::usageName(params.usage) + ".bin");

  std::optional<sh::DecompositionTable> table;
  std::string how;
  if (std::filesystem::exists(cache_file)) {
    table = sh::deserializeTable(readBytes(cache_file), params);
    how = table ? "read from cache " + cache_file.string() : "cache " + cache_file.string() + " was stale or corrupt; rebuilt";
  }
  if (!table) {
    table = sh::buildDecompositionTable(params);
    if (how.empty()) how = "built";
    if (!io::writeBytesAtomically(cache_file, sh::serializeTable(*table))) how += " (could not write the cache)";
  }

  IsdSetup setup;
  setup.table.lmax = lmax;
  setup.table.sigma_count = params.sigma_count;
  setup.table.aspect_count = params.aspect_count;
  setup.table.log_sigma_min = static_cast<float>(std::log(params.sigma_min));
  setup.table.log_sigma_step =
      static_cast<float>((std::log(params.sigma_max) - std::log(params.sigma_min)) / (params.sigma_count - 1));
  setup.table.aspect_min = static_cast<float>(params.aspect_min);
  setup.table.aspect_step = static_cast<float>((1.0 - params.aspect_min) / (params.aspect_count - 1));
  for (const sh::Vec3& d : table->directions)
    setup.table.directions.emplace_back(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z), 0.0f);
  setup.table.weights = table->gpuWeights();
  setup.env = env;
  setup.variant = variant;
  setup.usage = usage;
  setup.shader_cache_dir = cache_dir;
  if (timing) {
    timing->ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    timing->description = how + ", " + std::to_string(params.sigma_count) + " sigma x " +
                          std::to_string(params.aspect_count) + " aspect cells, sigma " +
                          std::to_string(params.sigma_min) + ".." + std::to_string(params.sigma_max) + " rad";
  }
  return setup;
}

}  // namespace isd::render
