// The resident set size of this process (VmRSS in /proc/self/status), for the soak's flatness
// check. Linux only; 0 where /proc is unavailable.
#pragma once

#include <cstdint>

namespace isd::app {

uint64_t residentBytes();

}  // namespace isd::app
