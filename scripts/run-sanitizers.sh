#!/usr/bin/env bash
# The whole test suite under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer:
# installs what is missing, builds in ./build-sanitize (RelWithDebInfo, portable, no ccache
# sharing with the Release build), runs ctest there. Any report fails the test that ran into it.
# Too long for CI on 2 cores (measured in docs/robustness.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ACTIVESURF_SETUP_PACKAGES_ONLY=1 "$here/scripts/setup.sh"
build_dir="${ACTIVESURF_SANITIZE_DIR:-$here/build-sanitize}"
jobs="${ACTIVESURF_JOBS:-$(nproc)}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACTIVESURF_NATIVE=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$build_dir" -j"$jobs"
# halt_on_error: a report is a failure, not a log line. Python's own allocations are not ours:
# the sanitizer runtime is not preloaded into the interpreter, only our executables carry it.
asan="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$here/scripts/lsan-suppressions.txt:print_suppressions=0"
status=0
ASAN_OPTIONS="$asan" ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" -LE mpi "$@" || status=$?
# The MPI tests with full unwinding (slower): Open MPI keeps what MPI_Init allocated until exit,
# and only a full stack shows it is Open MPI's (scripts/lsan-suppressions.txt).
ASAN_OPTIONS="$asan:fast_unwind_on_malloc=0" \
  ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" -L mpi "$@" || status=$?
exit "$status"
