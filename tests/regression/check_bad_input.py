#!/usr/bin/env python3
"""Bad input to a driver gives one clear error line naming the key or file, and exit != 0.

Usage: check_bad_input.py DRIVER
"""
import os
import subprocess
import sys
import tempfile

CASES = [
    # (yaml text, text the error must contain)
    ("radius: 1\nlevels: [1, 2]\nquadrature_point: 6\n", "quadrature_point: unknown key (did you mean 'quadrature_points'?)"),
    ("radius: one\nlevels: [1]\n", "radius: expected a number"),
    ("radius: -2\nlevels: [1]\n", "radius: must be positive"),
    ("levels: [1]\n", "radius: required value is missing"),
    ("radius: 1\nlevels: [0]\n", "levels: each level must be in [1, 7]"),
    ("radius: 1\nlevels: [1]\nquadrature_points: 5\n", "quadrature_points: no triangle quadrature rule with 5"),
    ("radius: 1\nlevels: [1\n", "malformed YAML at line"),
]


def main():
    driver = sys.argv[1]
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for i, (text, expected) in enumerate(CASES):
            path = os.path.join(tmp, f"case{i}.yaml")
            with open(path, "w") as f:
                f.write(text)
            r = subprocess.run([driver, path], capture_output=True, text=True, timeout=60)
            lines = r.stderr.strip().splitlines()
            ok = r.returncode != 0 and len(lines) == 1 and expected in lines[0] and path in lines[0]
            print(("ok   " if ok else "FAIL ") + repr(expected) + " -> " + repr(r.stderr.strip()))
            failures += not ok
        r = subprocess.run([driver, os.path.join(tmp, "missing.yaml")], capture_output=True, text=True)
        ok = r.returncode != 0 and "missing.yaml: cannot open file" in r.stderr
        print(("ok   " if ok else "FAIL ") + "unreadable file -> " + repr(r.stderr.strip()))
        failures += not ok
    print(f"{len(CASES) + 1 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
