#!/usr/bin/env python3
"""Every driver's command line: --help (exit 0) lists the options and exit codes; a missing
scenario, an unknown option, an option without its value or an empty --output file name is one
line on stderr, exit 2.

Usage: check_command_line.py DRIVER [DRIVER ...]
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import report  # noqa: E402


def main():
    checks = {}
    for driver in sys.argv[1:]:
        name = os.path.basename(driver)
        r = subprocess.run([driver, "--help"], capture_output=True, text=True, timeout=30)
        checks[f"{name} --help"] = r.returncode == 0 and "Exit codes: 0 done" in r.stdout and "scenario" in r.stdout
        for args, what in (([], "scenario is required"), (["x.yaml", "--colour"], "--colour"),
                           (["x.yaml", "x.yaml"], "not expected")):
            r = subprocess.run([driver] + args, capture_output=True, text=True, timeout=30)
            lines = r.stderr.strip().splitlines()
            checks[f"{name} {' '.join(args) or '(nothing)'}: exit 2, one line"] = (
                r.returncode == 2 and len(lines) == 1 and lines[0].startswith(name + ": ") and what in lines[0])
        # An empty file name (where would the output go?) is a malformed option.
        if "--output" in subprocess.run([driver, "--help"], capture_output=True, text=True).stdout:
            r = subprocess.run([driver, "x.yaml", "--output", ""], capture_output=True, text=True, timeout=30)
            lines = r.stderr.strip().splitlines()
            checks[f"{name} --output '': exit 2, one line"] = (
                r.returncode == 2 and len(lines) == 1 and "--output: a file name must not be empty" in lines[0])
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
