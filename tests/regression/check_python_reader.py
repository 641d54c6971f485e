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

FRAMES, VERTICES, SURFACE_POINTS = 4, 4, 9
# Cell 1 divides between frames 1 and 2 into cells 2 and 3: (first frame, frames, lineage).
CELLS = {0: (0, 4, (-1, 0.0, 0, 0, 1.0)), 1: (0, 2, (-1, 0.0, 0, 1, 1.125)),
         2: (2, 2, (1, 0.75, 1, 1, 0.75)), 3: (2, 2, (1, 0.75, 1, 1, 0.875))}
LINEAGE = ["parent", "birth_time", "generation", "founder", "birth_volume"]
SURFACE_TRIANGLES = [[0, 4, 5], [4, 1, 6], [5, 6, 2], [4, 6, 5], [0, 5, 7], [7, 8, 3]]
COLUMNS = ["pressure", "volume", "area", "energy", "adhesion_energy", "contact_area"]


def main():
    path, postproc = sys.argv[1], sys.argv[2]
    sys.path.insert(0, postproc)
    from activesurf.trajectory import Trajectory

    tr = Trajectory(path)
    checks = {
        "frames and times": tr.frames == FRAMES and np.array_equal(tr.time, 0.5 * np.arange(FRAMES)),
        "configuration": tr.configuration == "time: {end: 1.0}",
        "statistics, all 8 columns": np.array_equal(
            tr.statistics, 10.0 * np.arange(8)[None, :] + np.arange(FRAMES)[:, None]
            + np.where(np.arange(8) == 7, 0.25, 0)[None, :]),
        "cell ids": [cell["id"] for cell in tr.cells] == sorted(CELLS),
        "living cells per frame": [[c["id"] for c, _ in tr.living(f)] for f in range(FRAMES)]
        == [[0, 1], [0, 1], [0, 2, 3], [0, 2, 3]] and [c["id"] for c, _ in tr.living(-1)] == [0, 2, 3],
    }
    i = np.arange(3 * VERTICES)[None, :]
    j = np.arange(3 * SURFACE_POINTS)[None, :]
    for cell in tr.cells:
        c = cell["id"]
        first, count, lineage = CELLS[c]
        frames = np.arange(first, first + count)
        k = frames[:, None]
        checks[f"cell {c} frames"] = cell["first_frame"] == first and np.array_equal(cell["frames"], frames)
        checks[f"cell {c} lineage"] = tuple(cell[name] for name in LINEAGE) == lineage
        checks[f"cell {c} triangles"] = np.array_equal(cell["triangles"], [[0, 1, 2], [0, 2, 3]])
        checks[f"cell {c} positions"] = np.array_equal(
            cell["positions"].reshape(count, -1), 0.5 * k + c + i / 1024)
        checks[f"cell {c} velocities"] = np.array_equal(
            cell["velocities"].reshape(count, -1), -0.5 * k - 0.25 * c - i / 512)
        checks[f"cell {c} surface triangles"] = np.array_equal(cell["surface_triangles"], SURFACE_TRIANGLES)
        checks[f"cell {c} surface positions"] = np.array_equal(
            cell["surface_positions"].reshape(count, -1), 0.25 * k - c + j / 256)
        checks[f"cell {c} surface velocities"] = np.array_equal(
            cell["surface_velocities"].reshape(count, -1), 2.0 * k + 0.5 * c - j / 128)
        for s, name in enumerate(COLUMNS):
            checks[f"cell {c} {name}"] = np.array_equal(cell[name], 1 + s + 0.125 * frames + c / 64)
    return report({name: bool(ok) for name, ok in checks.items()})


if __name__ == "__main__":
    sys.exit(main())
