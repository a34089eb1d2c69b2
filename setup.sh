#!/usr/bin/env bash
# Set up psplat on Debian 12: install the Debian packages that are missing, build, and render
# the default scene (the paper's Fig. 7 checkerboard) to checkerboard.png.
#   ./setup.sh            install, build, render
#   ./setup.sh --build    install and build only
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev nlohmann-json3-dev libpng-dev zlib1g-dev libopenexr-dev libimath-dev
  libgtest-dev libbenchmark-dev libgmp-dev libtinygltf-dev libcairo2-dev fonts-dejavu-core libcli11-dev
  libglfw3-dev xvfb xauth
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)"

if [ "${1:-}" != "--build" ]; then
  ./build/psplat render checkerboard --show-k -o checkerboard.png --stats checkerboard.json
  echo "setup: wrote checkerboard.png ($(grep -o '"device": "[^"]*"' checkerboard.json))"
fi
