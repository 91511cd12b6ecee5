#!/usr/bin/env bash
# Installs the Debian packages grainwave needs (only the missing ones, so it is idempotent),
# then configures and builds with CMake + Ninja.
#   scripts/setup.sh [BUILD_DIR] [extra cmake args...]
# Environment: GW_BUILD_TYPE (default Release), GW_WERROR (ON in CI), GW_SANITIZE (ON for ASan+UBSan).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)

packages=(
  build-essential cmake ninja-build ccache pkg-config git python3 python3-matplotlib bc
  libeigen3-dev libfftw3-dev libhdf5-openmpi-dev libdeal.ii-dev
  catch2 libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libxdmf-dev libxml2-dev libboost-dev python3-vtk9 python3-h5py python3-numpy
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing missing Debian packages: ${missing[*]}" >&2
  if [[ $(id -u) -eq 0 ]]; then sudo_cmd=(); else sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir=${1:-"$here/build"}
shift || true
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$here" -B "$build_dir" -G Ninja \
  -DCMAKE_BUILD_TYPE="${GW_BUILD_TYPE:-Release}" \
  -DGW_WERROR="${GW_WERROR:-OFF}" -DGW_SANITIZE="${GW_SANITIZE:-OFF}" \
  "${launcher[@]}" "$@" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
