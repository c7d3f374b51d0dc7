#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite (ctest; image tests on lavapipe
# with Vulkan validation on and fatal).
# With ISD_CI_EXTENDED=1 (set by .ci/run) it then also runs the robustness jobs
# (docs/robustness.md): the whole suite again under ASan + UBSan (scripts/sanitize.sh, build-asan/)
# and every fuzz target for ISD_FUZZ_SECONDS seconds each (scripts/fuzz.sh, build-fuzz/; default 45).
source "$(dirname "$0")/common.sh"
install_missing_packages
build_release
cd "$isd_root/build"
ctest --output-on-failure --timeout 600 -j "$(nproc)" "$@"
if [ "${ISD_CI_EXTENDED:-0}" = 1 ]; then
  bash "$isd_root/scripts/sanitize.sh"
  bash "$isd_root/scripts/fuzz.sh" "${ISD_FUZZ_SECONDS:-45}"
fi
