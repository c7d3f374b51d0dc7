// The resident set size of this process (VmRSS in /proc/self/status), for the soak's flatness
// check. Linux only; 0 where /proc is unavailable.
#pragma once

#include <cstdint>

namespace isd::app {

uint64_t residentBytes();

// Makes glibc's malloc use one arena for every thread; call before any thread starts. The Vulkan
// driver's worker threads otherwise each get an arena on first contention, and RSS then steps
// up by 10-30 MiB at times that differ from run to run: allocator layout, not memory held
// (measured for `isd soak`: docs/robustness.md). A no-op where the C library is not glibc.
void useOneMallocArena();

}  // namespace isd::app
