#!/usr/bin/env bash
# Set up psplat on Debian 12: install the Debian packages that are missing, build, and render
# the default scene (the paper's Fig. 7 checkerboard) to checkerboard.png.
#   ./setup.sh            install, build, render
#   ./setup.sh --build    install and build only
#   --data                also install the Debian packages that hold the head CT and terrain data
#                         (scenes/head_ct.json, scenes/terrain.json); combines with either form
#   --mpi                 also install MPI and IceT and build psplat_mpi, the distributed renderer
#                         (-DPSPLAT_MPI=ON, docs/distributed.md); combines with the others
set -euo pipefail
cd "$(dirname "$0")"

build_only=false
data=false
mpi=false
for arg in "$@"; do
  case "$arg" in
    --build) build_only=true ;;
    --data) data=true ;;
    --mpi) mpi=true ;;
    *) echo "setup: unknown option $arg (use --build, --data, --mpi or several)" >&2; exit 2 ;;
  esac
done

packages=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev libvulkan-volk-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev nlohmann-json3-dev libpng-dev zlib1g-dev libzstd-dev libopenexr-dev libimath-dev
  libgtest-dev libbenchmark-dev libgmp-dev libtinygltf-dev libcairo2-dev fonts-dejavu-core libcli11-dev
  libglfw3-dev xvfb xauth
)
# The data scenes' files, read where the packages put them.
data_files=(/usr/share/doc/invesalius-examples/examples/Cranium.inv3
            /usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz)
if $data; then
  packages+=(invesalius-examples python-matplotlib-data)
fi
# Open MPI 4.1, and IceT, which Debian 12 packages inside ParaView: paraview-dev has IceT.h and
# IceTMPI.h, paraview (which it pulls in) the libraries (cmake/psplat_mpi.cmake).
cmake_options=()
if $mpi; then
  packages+=(libopenmpi-dev openmpi-bin paraview-dev)
  cmake_options+=(-DPSPLAT_MPI=ON)
fi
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

if $data; then
  for f in "${data_files[@]}"; do
    # Minimal images may keep dpkg from unpacking /usr/share/doc (a path-exclude in /etc/dpkg/dpkg.cfg.d).
    [ -f "$f" ] || echo "setup: $f is missing although its package is installed; is /usr/share/doc excluded in /etc/dpkg/dpkg.cfg.d?" >&2
  done
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${cmake_options[@]}"
cmake --build build -j"$(nproc)"

if ! $build_only; then
  ./build/psplat render checkerboard --show-k -o checkerboard.png --stats checkerboard.json
  echo "setup: wrote checkerboard.png ($(grep -o '"device": "[^"]*"' checkerboard.json))"
fi
