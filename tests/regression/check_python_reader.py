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

FRAMES = 5
# Cell 1 divides between frames 1 and 2 into cells 2 and 3: (first frame, frames, lineage).
CELLS = {0: (0, 5, (-1, 0.0, 0, 0, 1.0)), 1: (0, 2, (-1, 0.0, 0, 1, 1.125)),
         2: (2, 3, (1, 0.75, 1, 1, 0.75)), 3: (2, 3, (1, 0.75, 1, 1, 0.875))}
# Cell 0 is remeshed between frames 2 and 3: its meshes (first frame, frames, vertices,
# surface points, triangles, surface triangles).
FIRST_MESH = ([[0, 1, 2], [0, 2, 3]], [[0, 4, 5], [4, 1, 6], [5, 6, 2], [4, 6, 5], [0, 5, 7], [7, 8, 3]])
SECOND_MESH = ([[0, 1, 2], [0, 2, 3], [0, 3, 1], [4, 2, 1], [4, 3, 2], [4, 1, 3]],
               ((5 * np.arange(72)) % 14).reshape(24, 3))
MESHES = {0: [(0, 3, 4, 9) + FIRST_MESH, (3, 2, 5, 14) + SECOND_MESH]}
LINEAGE = ["parent", "birth_time", "generation", "founder", "birth_volume"]
COLUMNS = ["pressure", "volume", "area", "energy", "adhesion_energy", "contact_area", "remeshed_aspect"]


def check_mesh(checks, label, c, mesh, expected):
    first, count, vertices, points, triangles, surface_triangles = expected
    k = np.arange(first, first + count)[:, None]
    i = np.arange(3 * vertices)[None, :]
    j = np.arange(3 * points)[None, :]
    checks[f"{label} frames"] = mesh["first_frame"] == first and np.array_equal(mesh["frames"], k[:, 0])
    checks[f"{label} triangles"] = np.array_equal(mesh["triangles"], triangles)
    checks[f"{label} positions"] = np.array_equal(mesh["positions"].reshape(count, -1), 0.5 * k + c + i / 1024)
    checks[f"{label} velocities"] = np.array_equal(
        mesh["velocities"].reshape(count, -1), -0.5 * k - 0.25 * c - i / 512)
    checks[f"{label} surface triangles"] = np.array_equal(mesh["surface_triangles"], surface_triangles)
    checks[f"{label} surface positions"] = np.array_equal(
        mesh["surface_positions"].reshape(count, -1), 0.25 * k - c + j / 256)
    checks[f"{label} surface velocities"] = np.array_equal(
        mesh["surface_velocities"].reshape(count, -1), 2.0 * k + 0.5 * c - j / 128)
    for s, name in enumerate(COLUMNS):
        checks[f"{label} {name}"] = np.array_equal(mesh[name], 1 + s + 0.125 * k[:, 0] + c / 64)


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
        == [[0, 1], [0, 1], [0, 2, 3], [0, 2, 3], [0, 2, 3]] and [c["id"] for c, _ in tr.living(-1)] == [0, 2, 3],
    }
    for cell in tr.cells:
        c = cell["id"]
        first, count, lineage = CELLS[c]
        frames = np.arange(first, first + count)
        checks[f"cell {c} frames"] = cell["first_frame"] == first and np.array_equal(cell["frames"], frames)
        checks[f"cell {c} lineage"] = tuple(cell[name] for name in LINEAGE) == lineage
        for s, name in enumerate(COLUMNS):
            checks[f"cell {c} {name} over its life"] = np.array_equal(cell[name], 1 + s + 0.125 * frames + c / 64)
        meshes = MESHES.get(c, [(first, count, 4, 9) + FIRST_MESH])
        checks[f"cell {c} mesh count"] = len(cell["meshes"]) == len(meshes)
        for m, (mesh, expected) in enumerate(zip(cell["meshes"], meshes)):
            check_mesh(checks, f"cell {c} mesh {m}", c, mesh, expected)
        if len(meshes) == 1:
            check_mesh(checks, f"cell {c}", c, cell, meshes[0])
        else:
            checks[f"cell {c}: no single mesh at the top level"] = cell["positions"] is None
    # living() gives the remeshed cell on its mesh of that frame, rows counted from that mesh.
    for f, (m, row) in {2: (0, 2), 3: (1, 0), 4: (1, 1)}.items():
        view, r = next((v, r) for v, r in tr.living(f) if v["id"] == 0)
        mesh = tr.cells[0]["meshes"][m]
        checks[f"living({f}): cell 0 on mesh {m}, row {row}"] = (
            r == row and np.array_equal(view["positions"][r], mesh["positions"][row])
            and np.array_equal(view["triangles"], mesh["triangles"]) and view["volume"][r] == mesh["volume"][row])
    return report({name: bool(ok) for name, ok in checks.items()})


if __name__ == "__main__":
    sys.exit(main())
