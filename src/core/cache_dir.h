// Where derived data (SH tables, generated SPIR-V) is cached between runs:
// $ISD_CACHE_DIR, else $XDG_CACHE_HOME/isd, else $HOME/.cache/isd, else ./.cache/isd.
#pragma once

#include <filesystem>

namespace isd {

std::filesystem::path cacheDirectory();

}  // namespace isd
