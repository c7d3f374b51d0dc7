// The on-disk cache of decomposition tables: load the binary file (sh::serializeTable format) if
// it matches the requested parameters and the current direction set, else build and rewrite it.
#pragma once

#include <filesystem>

#include "sh/decomposition_table.h"

namespace isd::sh_cli {

// `rebuilt` (optional) reports whether the table had to be built (missing, stale or corrupt
// file). The file is replaced atomically; a cache that cannot be written is reported on stderr
// and the freshly built table is still returned.
sh::DecompositionTable loadOrBuildTable(const std::filesystem::path& path, const sh::DecompositionTableParams& params,
                                        int threads = 0, bool* rebuilt = nullptr);

}  // namespace isd::sh_cli
