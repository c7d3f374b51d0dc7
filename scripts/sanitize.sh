#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/,
# -DISD_SANITIZE=ON) and runs the whole unit + image test suite under them on lavapipe, Vulkan
# validation on and fatal as in the normal suite. Extra ctest arguments are passed on.
# Leaks inside the Vulkan loader/driver/layers are suppressed by tests/sanitizer/lsan.supp
# (documented there and in docs/robustness.md); nothing in the project's own code is.
source "$(dirname "$0")/common.sh"
install_missing_packages
build_dir="$isd_root/build-asan"
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S "$isd_root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DISD_SANITIZE=ON
fi
cmake --build "$build_dir" -j "$(nproc)"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$isd_root/tests/sanitizer/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# A sanitizer build is 2-4x slower; the benchmark smoke run is the normal suite's job.
cd "$build_dir"
# Everything that never creates a Vulkan device: ASan, UBSan and LeakSanitizer.
ctest --output-on-failure --timeout 1200 -j "$(nproc)" -E '^BenchmarkQuick$' -LE vulkan "$@"
# Tests labelled `vulkan`: ASan and UBSan, leak detection off. At exit lavapipe, LLVM and the
# validation layers leave allocations whose stacks lie in libraries the loader has already unloaded
# (vkDestroyInstance dlcloses them), so LeakSanitizer reports them as "<unknown module>" frames that
# no suppression can name. Measured before this split: 24 such reports, every frame unknown or in
# the allocator, none in the project's code. The project's own Vulkan-side memory is covered by
# RAII handles and by `isd soak` (device memory exactly flat, RSS flat after warm-up).
ASAN_OPTIONS="${ASAN_OPTIONS}:detect_leaks=0" \
  ctest --output-on-failure --timeout 1200 -j "$(nproc)" -E '^BenchmarkQuick$' -L vulkan "$@"
