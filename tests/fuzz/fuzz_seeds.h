// The seed corpus the project makes with its own code: for each fuzz target a few small, valid
// inputs that reach deep into the parser (GLB and .gltf with data URIs and an embedded PNG, EXR in
// several compressions, flat and run-length .hdr, SH coefficient JSON, a serialized table).
// scripts/fuzz.sh adds the shared assets' small scenes and envmaps beside them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace isd::fuzz {

struct Seed {
  std::string target;  // a name from targetNames()
  std::string name;    // file name inside the target's corpus folder
  std::vector<uint8_t> bytes;
};

std::vector<Seed> makeFuzzSeeds();

}  // namespace isd::fuzz
