#!/usr/bin/env bash
# Set up (install missing packages, build), then run the default scenario: an adhering cell
# doublet coming to rest (yaml/doublet.yaml); output in the build folder.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
build_dir="${ACTIVESURF_BUILD_DIR:-$here/build}"
cd "$here"
"$build_dir/drivers/activesurf-run" yaml/doublet.yaml --output "$build_dir/doublet.h5" --force  # replaced on every run
