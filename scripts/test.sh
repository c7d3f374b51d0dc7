#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite (ctest; image tests on lavapipe
# with Vulkan validation on and fatal).
source "$(dirname "$0")/common.sh"
install_missing_packages
build_release
cd "$isd_root/build"
ctest --output-on-failure --timeout 600 -j "$(nproc)" "$@"
