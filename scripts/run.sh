#!/usr/bin/env bash
# Install what is missing, build, and render the built-in default scene to out/default.{exr,png}.
source "$(dirname "$0")/common.sh"
install_missing_packages
build_release
mkdir -p "$isd_root/out"
"$isd_root/build/isd" render --out "$isd_root/out/default.exr" --png "$isd_root/out/default.png" "$@"
