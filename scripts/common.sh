# Shared by scripts/run.sh and scripts/test.sh: install the Debian packages that are missing (only
# then is apt-get run), and configure + build the Release tree in build/. Idempotent and quick
# when nothing changed.
set -euo pipefail

ISD_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools glslang-dev spirv-tools
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libopenexr-dev libstb-dev libgtest-dev
  python3 python3-numpy python3-matplotlib
  clang libclang-rt-14-dev xvfb xauth
)

isd_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

install_missing_packages() {
  local missing=()
  for package in "${ISD_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "installing missing packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build_release() {
  if [ ! -f "$isd_root/build/build.ninja" ]; then
    cmake -S "$isd_root" -B "$isd_root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
  fi
  cmake --build "$isd_root/build" -j "$(nproc)"
}
