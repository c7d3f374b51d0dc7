#include "core/cache_dir.h"

#include <cstdlib>

namespace isd {

std::filesystem::path cacheDirectory() {
  auto from = [](const char* name) -> const char* {
    const char* value = std::getenv(name);
    return value && *value ? value : nullptr;
  };
  if (const char* dir = from("ISD_CACHE_DIR")) return dir;
  if (const char* dir = from("XDG_CACHE_HOME")) return std::filesystem::path(dir) / "isd";
  if (const char* home = from("HOME")) return std::filesystem::path(home) / ".cache" / "isd";
  return std::filesystem::path(".cache") / "isd";
}

}  // namespace isd
