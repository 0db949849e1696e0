#!/usr/bin/env bash
# polydem set-up on Debian 12: installs the Debian packages polydem needs (quietly, only the
# missing ones), then configures and builds Release into build/.
#   scripts/setup.sh            install + build
#   scripts/setup.sh --no-build install only
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build libeigen3-dev libcgal-dev libhdf5-dev libvtk9-dev
          libgtest-dev libbenchmark-dev python3-numpy python3-matplotlib python3-h5py python3-pandas
          python3-vtk9 python3-pytest xvfb clang libclang-rt-14-dev libomp-dev libomp-14-dev
          libopenmpi-dev openmpi-bin)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "polydem setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

[ "${1:-}" = "--no-build" ] && exit 0
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
echo "polydem setup: built build/polydem"
