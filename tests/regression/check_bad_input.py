#!/usr/bin/env python3
"""Bad input to a driver gives one clear error line naming the key or file, and exit != 0.

Usage: check_bad_input.py {geometry|flow} DRIVER
"""
import os
import subprocess
import sys
import tempfile

GEOMETRY_CASES = [
    # (yaml text, text the error must contain)
    ("radius: 1\nlevels: [1, 2]\nquadrature_point: 6\n", "quadrature_point: unknown key (did you mean 'quadrature_points'?)"),
    ("radius: one\nlevels: [1]\n", "radius: expected a number"),
    ("radius: -2\nlevels: [1]\n", "radius: must be positive"),
    ("levels: [1]\n", "radius: required value is missing"),
    ("radius: 1\nlevels: [0]\n", "levels: each level must be in [1, 7]"),
    ("radius: 1\nlevels: [1]\nquadrature_points: 5\n", "quadrature_points: no triangle quadrature rule with 5"),
    ("radius: 1\nlevels: [1\n", "malformed YAML at line"),
]

FLOW_OK = ("radius: 1\nviscosity: 1\nfriction: 4\npressure: 2\nbending_moduli: [0]\nlevels: [1]\n"
           "tension_pattern:\n  - {A: 0, a: 0, value: 3.5}\n")
FLOW_CASES = [
    (FLOW_OK + "viscosty: 2\n", "viscosty: unknown key (did you mean 'viscosity'?)"),
    (FLOW_OK.replace("viscosity: 1", "viscosity: fast"), "viscosity: expected a number, got 'fast'"),
    (FLOW_OK.replace("viscosity: 1", "viscosity: 0"), "viscosity: must be positive"),
    (FLOW_OK.replace("viscosity: 1", "viscosity: -1"), "viscosity: must be positive"),
    (FLOW_OK.replace("pressure: 2\n", ""), "pressure: required value is missing"),
    (FLOW_OK.replace("friction: 4", "friction: -4"), "friction: must be >= 0"),
    (FLOW_OK.replace("bending_moduli: [0]", "bending_moduli: [-1]"), "bending_moduli: each bending modulus must be >= 0"),
    (FLOW_OK.replace("{A: 0, a: 0, value: 3.5}", "{A: 1, a: 2, value: 1}"), "tension_pattern[0].a: need 0 <= |a| <= A"),
    (FLOW_OK.replace("{A: 0, a: 0, value: 3.5}", "{A: 0, a: 0, valeu: 1}"), "tension_pattern[0].value: required value is missing"),
    (FLOW_OK.replace("levels: [1]", "levels: 1"), "levels: expected a list"),
    (FLOW_OK.replace("{A: 0, a: 0, value: 3.5}", "{A: 2147483647, a: 0, value: 1}"),
     "tension_pattern[0].A: must be in [0, 200], got 2147483647"),
    (FLOW_OK.replace("pressure: 2", "pressure: .inf"), "pressure: expected a finite number, got '.inf'"),
    (FLOW_OK + "sphere_fit: exact\n", "sphere_fit: must be limit_points, curvature or equilibrium, got 'exact'"),
    (FLOW_OK.replace("value: 3.5", "value: 0") + "sphere_fit: equilibrium\n", "sphere_fit: equilibrium needs a uniform tension"),
]


def main():
    cases = {"geometry": GEOMETRY_CASES, "flow": FLOW_CASES}[sys.argv[1]]
    driver = sys.argv[2]
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for i, (text, expected) in enumerate(cases):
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
    print(f"{len(cases) + 1 - failures} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
