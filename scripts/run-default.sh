#!/usr/bin/env bash
# Set up (install missing packages, build), then run the default scenario.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
build_dir="${ACTIVESURF_BUILD_DIR:-$here/build}"
cd "$here"
"$build_dir/drivers/activesurf-geometry" yaml/sphere_geometry.yaml
