"""Shared by the regression scripts: one line per check, then 'N passed, N failed'; whether
they run under scripts/run-sanitizers.sh."""
import os

# Under scripts/run-sanitizers.sh (it sets ASAN_OPTIONS) the drivers run ~10x slower, and
# AddressSanitizer reserves terabytes of address space, so no address-space limit there.
SANITIZED = "ASAN_OPTIONS" in os.environ
SLOWDOWN = 10 if SANITIZED else 1


def report(checks):
    """Prints each named check and the summary line; returns the process exit code."""
    for name, ok in checks.items():
        print(("ok   " if ok else "FAIL ") + name)
    failed = sum(not ok for ok in checks.values())
    print(f"{len(checks) - failed} passed, {failed} failed")
    return 1 if failed else 0
