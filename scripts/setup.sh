#!/usr/bin/env bash
# Installs the Debian packages activesurf needs (only those missing), then configures and
# builds it in ./build. Sourced-free: call it, or let run-default.sh / run-tests.sh call it.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${ACTIVESURF_BUILD_DIR:-$here/build}"

packages=(
  g++ make cmake pkg-config ccache
  libsundials-dev libsuitesparse-dev libeigen3-dev libhdf5-dev libyaml-cpp-dev
  libopenmpi-dev openmpi-bin libgtest-dev libosd-dev libnanoflann-dev libcli11-dev libmetis-dev libopenblas0-serial libcgal-dev
  python3 python3-h5py python3-numpy python3-matplotlib python3-pytest python3-yaml python3-pip
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "activesurf setup: installing ${missing[*]}"
  if [[ $(id -u) -eq 0 ]]; then sudo=(); elif command -v sudo >/dev/null; then sudo=(sudo); else
    echo "activesurf setup: missing packages (${missing[*]}) and not root; rerun as root" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# ACTIVESURF_SETUP_PACKAGES_ONLY=1: stop here (scripts that configure their own build).
[[ "${ACTIVESURF_SETUP_PACKAGES_ONLY:-0}" == 1 ]] && exit 0

jobs="${ACTIVESURF_JOBS:-$(nproc)}"
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" >/dev/null
cmake --build "$build_dir" -j"$jobs"
