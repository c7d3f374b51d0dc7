// The parsers the fuzz targets exercise, callable by name so that the libFuzzer targets, the seed
// writer and the regression replay test (a normal ctest test) all run exactly the same code.
// Contract under test: for any bytes, a parser returns normally or throws isd::Error; anything
// else (another exception, a crash, a sanitizer report, a hang) is a bug.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace isd::fuzz {

// "gltf" (.gltf JSON), "glb", "exr", "hdr", "sh_coeffs" (SH coefficient JSON), "table_cache".
const std::vector<std::string>& targetNames();

// Runs the parser behind `target` on `bytes`; throws isd::Error for bad input (and
// std::invalid_argument for an unknown target name).
void parseAs(const std::string& target, std::span<const uint8_t> bytes);


}  // namespace isd::fuzz
