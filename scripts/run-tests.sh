#!/usr/bin/env bash
# Set up (install missing packages, build), then run the whole test suite (C++ and Python).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
build_dir="${ACTIVESURF_BUILD_DIR:-$here/build}"
ctest --test-dir "$build_dir" --output-on-failure -j"${ACTIVESURF_JOBS:-$(nproc)}"
