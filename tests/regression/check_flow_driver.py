#!/usr/bin/env python3
"""End-to-end: activesurf-flow on a small scenario writes a file the post-processing reads,
with the mesh sizes of the requested levels and an error that falls under refinement.

Usage: check_flow_driver.py DRIVER POSTPROC_DIR
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import report  # noqa: E402

SCENARIO = """radius: 1.0
viscosity: 1.0
friction: 4.0
spontaneous_curvature: 1.0
pressure: 2.0
bending_moduli: [0.0]
levels: [2, 3]
tension_pattern:
  - {A: 0, a: 0, value: 3.5449077018110318}
  - {A: 2, a: 1, value: 0.25}
  - {A: 3, a: -2, value: 0.4444444444444444}
"""


def main():
    driver, postproc = sys.argv[1], sys.argv[2]
    sys.path.insert(0, postproc)
    from activesurf.sphere_flow import read_level, read_sphere_flow

    with tempfile.TemporaryDirectory() as tmp:
        yaml_path, h5 = os.path.join(tmp, "s.yaml"), os.path.join(tmp, "s.h5")
        with open(yaml_path, "w") as f:
            f.write(SCENARIO)
        subprocess.run([driver, yaml_path, "--output", h5], check=True, capture_output=True, timeout=300)
        cases = read_sphere_flow(h5)
        checks = {
            "one case": len(cases) == 1,
            "levels 2, 3": list(cases[0]["level"]) == [2, 3],
            # The tension-gradient-driven flow converges (the full error of this weak pattern
            # is dominated by the valence-5 curvature defect, docs/sphere-flow.md).
            "gradient-driven error falls": cases[0]["gradient_error"][1] < 0.5 * cases[0]["gradient_error"][0],
            "gradient-driven error small": cases[0]["gradient_error"][1] < 1e-3,
        }
        pos, vel, tri = read_level(h5, 0, 3)
        checks["642 vertices"] = pos.shape == (642, 3) and vel.shape == (642, 3)
        checks["1280 triangles"] = tri.shape == (1280, 3) and tri.min() == 0 and tri.max() == 641
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
