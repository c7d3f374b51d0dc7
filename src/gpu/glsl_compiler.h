// GLSL -> SPIR-V at run time (glslang as a library), for shaders generated per (L, envmap) with
// their constants baked in. `includes` resolves every #include by file name; compile errors throw
// isd::Error(kInternal) with glslang's log, since generated code that fails is a bug.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace isd::gpu {

std::vector<uint32_t> compileComputeShader(const std::string& source, const std::map<std::string, std::string>& includes,
                                           const std::string& display_name);

}  // namespace isd::gpu
