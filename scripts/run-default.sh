#!/usr/bin/env bash
# Set up (install missing packages, build), then run the default scenario: a prolate
# spheroid relaxing to a sphere (yaml/spheroid_relaxation.yaml); output in the build folder.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
build_dir="${ACTIVESURF_BUILD_DIR:-$here/build}"
cd "$here"
"$build_dir/drivers/activesurf-run" yaml/spheroid_relaxation.yaml --output "$build_dir/spheroid_relaxation.h5"
