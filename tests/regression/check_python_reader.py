#!/usr/bin/env python3
"""The Python reader users call (postproc/activesurf/trajectory.py) on a file written by the
C++ writer: every column against the formulas of tests/support/reference_trajectory.hpp.

Usage: check_python_reader.py FILE.h5 POSTPROC_DIR
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import report  # noqa: E402

FRAMES, CELLS, VERTICES, SURFACE_POINTS = 3, 2, 4, 9
SURFACE_TRIANGLES = [[0, 4, 5], [4, 1, 6], [5, 6, 2], [4, 6, 5], [0, 5, 7], [7, 8, 3]]
COLUMNS = ["pressure", "volume", "area", "energy", "adhesion_energy", "contact_area"]


def main():
    path, postproc = sys.argv[1], sys.argv[2]
    sys.path.insert(0, postproc)
    from activesurf.trajectory import Trajectory

    tr = Trajectory(path)
    k = np.arange(FRAMES)[:, None]
    i = np.arange(3 * VERTICES)[None, :]
    checks = {
        "frames and times": tr.frames == FRAMES and np.array_equal(tr.time, 0.5 * np.arange(FRAMES)),
        "configuration": tr.configuration == "time: {end: 1.0}",
        "statistics, all 8 columns": np.array_equal(
            tr.statistics, 10.0 * np.arange(8)[None, :] + k + np.where(np.arange(8) == 7, 0.25, 0)[None, :]),
        "cell count": len(tr.cells) == CELLS,
    }
    for c, cell in enumerate(tr.cells):
        checks[f"cell {c} triangles"] = np.array_equal(cell["triangles"], [[0, 1, 2], [0, 2, 3]])
        checks[f"cell {c} positions"] = np.array_equal(
            cell["positions"].reshape(FRAMES, -1), 0.5 * k + c + i / 1024)
        checks[f"cell {c} velocities"] = np.array_equal(
            cell["velocities"].reshape(FRAMES, -1), -0.5 * k - 0.25 * c - i / 512)
        j = np.arange(3 * SURFACE_POINTS)[None, :]
        checks[f"cell {c} surface triangles"] = np.array_equal(cell["surface_triangles"], SURFACE_TRIANGLES)
        checks[f"cell {c} surface positions"] = np.array_equal(
            cell["surface_positions"].reshape(FRAMES, -1), 0.25 * k - c + j / 256)
        checks[f"cell {c} surface velocities"] = np.array_equal(
            cell["surface_velocities"].reshape(FRAMES, -1), 2.0 * k + 0.5 * c - j / 128)
        for s, name in enumerate(COLUMNS):
            checks[f"cell {c} {name}"] = np.array_equal(cell[name], 1 + s + 0.125 * np.arange(FRAMES) + c / 64)
    return report({name: bool(ok) for name, ok in checks.items()})


if __name__ == "__main__":
    sys.exit(main())
