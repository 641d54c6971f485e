"""Shared reporting for the regression scripts: one line per check, then 'N passed, N failed'."""


def report(checks):
    """Prints each named check and the summary line; returns the process exit code."""
    for name, ok in checks.items():
        print(("ok   " if ok else "FAIL ") + name)
    failed = sum(not ok for ok in checks.values())
    print(f"{len(checks) - failed} passed, {failed} failed")
    return 1 if failed else 0
