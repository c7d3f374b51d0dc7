#include "sh_cli/table_cache.h"

#include <cstdio>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "io/atomic_file.h"

namespace isd::sh_cli {

sh::DecompositionTable loadOrBuildTable(const std::filesystem::path& path, const sh::DecompositionTableParams& params,
                                        int threads, bool* rebuilt) {
  sh::validateTableParams(params);
  {
    std::ifstream file(path, std::ios::binary);
    if (file) {
      const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
      if (auto table = sh::deserializeTable(bytes, params)) {
        if (rebuilt) *rebuilt = false;
        return *table;
      }
      std::fprintf(stderr, "isd: decomposition table cache %s is stale or corrupt; rebuilding\n", path.string().c_str());
    }
  }
  sh::DecompositionTable table = sh::buildDecompositionTable(params, threads);
  if (rebuilt) *rebuilt = true;
  const std::vector<uint8_t> bytes = sh::serializeTable(table);
  try {
    io::writeFileAtomically(path, [&](const std::filesystem::path& temp_path) {
      std::ofstream out(temp_path, std::ios::binary);
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
      out.close();
      if (!out) throw isd::Error(isd::ExitCode::kFileAccess, "cannot write " + path.string());
    });
  } catch (const isd::Error& error) {
    std::fprintf(stderr, "isd: warning: could not write the table cache: %s\n", error.what());
  }
  return table;
}

}  // namespace isd::sh_cli
