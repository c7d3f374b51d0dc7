// Writes the project-made seed corpus: OUT_DIR/<target>/<name> for every seed of makeFuzzSeeds().
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fuzz/fuzz_seeds.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  for (const isd::fuzz::Seed& seed : isd::fuzz::makeFuzzSeeds()) {
    const std::filesystem::path folder = std::filesystem::path(argv[1]) / seed.target;
    std::filesystem::create_directories(folder);
    std::ofstream out(folder / seed.name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(seed.bytes.data()), static_cast<std::streamsize>(seed.bytes.size()));
    if (!out) {
      std::fprintf(stderr, "cannot write %s\n", (folder / seed.name).c_str());
      return 3;
    }
  }
  return 0;
}
