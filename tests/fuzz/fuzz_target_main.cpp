// One libFuzzer entry point, built once per target with ISD_FUZZ_TARGET naming the parser
// (tests/fuzz/CMakeLists.txt). A clean isd::Error is the expected outcome for bad bytes; any other
// exception escaping a parser breaks its contract, so it aborts and libFuzzer keeps the input.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "core/error.h"
#include "fuzz/fuzz_parsers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    isd::fuzz::parseAs(ISD_FUZZ_TARGET, std::span<const uint8_t>(data, size));
  } catch (const isd::Error&) {
  } catch (const std::exception& failure) {
    std::fprintf(stderr, "fuzz target %s: escaped exception: %s\n", ISD_FUZZ_TARGET, failure.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz target %s: escaped a non-std exception\n", ISD_FUZZ_TARGET);
    std::abort();
  }
  return 0;
}
