"""Reader for activesurf-run trajectories (docs/output-format.md)."""
import h5py
import numpy as np


COLUMNS = ["pressure", "volume", "area", "energy", "adhesion_energy", "contact_area", "remeshed_aspect"]
MESH_DATA = ["triangles", "positions", "velocities", "surface_triangles", "surface_positions", "surface_velocities"]


class Trajectory:
    """Frames of a run: times, and per cell (by increasing id) positions/velocities
    (F_c x N x 3) of the control points, triangles (T x 3), scalars (pressure, volume, area,
    energy, adhesion energy share, energy-equivalent contact area, and remeshed_aspect, the worst
    aspect ratio of its net after its last remesh (0 before any, and in older files); F_c each), and the limit
    surface as simulated: surface_positions/surface_velocities (F_c x M x 3), surface_triangles
    (4T x 3) — absent (None) in files written before they were added. F_c is the number of
    frames the cell lives in: the frames first_frame, first_frame + 1, ... (`frames`, indices
    into `time`); a cell of a run without divisions lives in every frame. Each cell also has
    its lineage: id, parent (-1 for a scenario cell), birth_time, generation, founder (the
    scenario cell it descends from) and birth_volume.

    A cell remeshed during the run has several control meshes: cell["meshes"] lists them in
    order, each a dict with its own first_frame, frames, the six mesh datasets above and the
    scalars of its frames; such a cell's top-level mesh datasets are None (its scalars still
    span its whole life). `living(frame)` gives each living cell on the mesh it has in that
    frame, so code written for one mesh per cell reads remeshed cells too. Opens files that
    are still being written (HDF5 SWMR) or were cut short by a killed run."""

    def __init__(self, path):
        self.path = str(path)
        with h5py.File(self.path, "r", swmr=True) as f:
            if "time" not in f or "cells" not in f:
                raise ValueError(f"{self.path}: not an activesurf trajectory (no /time or /cells)")
            self.time = np.asarray(f["time"])
            self.configuration = _text(f.attrs.get("configuration", b""))
            self.statistics = np.asarray(f["statistics"])[: len(self.time)]
            self.cells = [self._read_cell(f["cells"][name], int(name))
                          for name in sorted(f["cells"].keys(), key=int)]

    def _read_mesh(self, g):
        first = int(g.attrs.get("first_frame", 0))
        # Cell data is written before the time: trim to the complete frames.
        n = max(0, min(g["scalars"].shape[0], len(self.time) - first))
        scalars = np.asarray(g["scalars"])[:n]
        mesh = {"first_frame": first, "frames": np.arange(first, first + n)}
        for name in MESH_DATA:
            if name not in g:  # files written before the limit-surface datasets existed
                mesh[name] = None
            elif name.endswith("triangles"):
                mesh[name] = np.asarray(g[name])
            else:
                mesh[name] = np.asarray(g[name])[:n]
        for s, name in enumerate(COLUMNS):
            # Files written before the 7th column (the remeshing event's memory) have 6.
            mesh[name] = scalars[:, s] if s < scalars.shape[1] else np.zeros(len(scalars))
        return mesh

    def _read_cell(self, g, id):
        meshes = [self._read_mesh(g)]
        while f"mesh_{len(meshes)}" in g:
            meshes.append(self._read_mesh(g[f"mesh_{len(meshes)}"]))
        meshes = [m for m in meshes if len(m["frames"]) > 0 or m is meshes[0]]
        cell = {
            "id": id,
            "parent": int(g.attrs.get("parent", -1)),
            "birth_time": float(g.attrs.get("birth_time", 0.0)),
            "generation": int(g.attrs.get("generation", 0)),
            "founder": int(g.attrs.get("founder", id)),
            "birth_volume": float(g.attrs.get("birth_volume", 0.0)),
            "first_frame": meshes[0]["first_frame"],
            "frames": np.concatenate([m["frames"] for m in meshes]),
            "meshes": meshes,
        }
        for name in COLUMNS:
            cell[name] = np.concatenate([m[name] for m in meshes])
        for name in MESH_DATA:
            cell[name] = meshes[0][name] if len(meshes) == 1 else None
        return cell

    @property
    def frames(self):
        return len(self.time)

    def living(self, frame):
        """The cells living in `frame` (negative counts from the end), as (cell, row) pairs:
        cell["positions"][row] is that cell in that frame (a remeshed cell: a view of it on the
        mesh of that frame, its scalars and mesh data rows from that mesh's first frame)."""
        if frame < 0:
            frame += self.frames
        out = []
        for c in self.cells:
            for m in c["meshes"]:
                if m["first_frame"] <= frame < m["first_frame"] + len(m["frames"]):
                    view = c if len(c["meshes"]) == 1 else {**c, **m}
                    out.append((view, frame - m["first_frame"]))
        return out


def reduced_volume(volume, area):
    """v = 6 sqrt(pi) V / A^(3/2): 1 for a sphere, smaller otherwise."""
    return 6 * np.sqrt(np.pi) * np.asarray(volume) / np.asarray(area) ** 1.5


def edge_lengths(triangles, positions):
    """Length of every edge (each once) of a mesh given by its triangles and vertex positions."""
    t = np.asarray(triangles)
    edges = np.unique(np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1), axis=0)
    return np.linalg.norm(positions[edges[:, 0]] - positions[edges[:, 1]], axis=1)


def worst_aspect_ratio(triangles, positions):
    """Largest aspect ratio of a mesh's triangles: longest edge / (2 sqrt(3) inradius), 1 for an
    equilateral triangle (the remeshing event's criterion, docs/user-guide.md, Remeshing)."""
    p = positions[np.asarray(triangles)]
    a, b, c = (np.linalg.norm(p[:, (k + 1) % 3] - p[:, (k + 2) % 3], axis=1) for k in range(3))
    s = (a + b + c) / 2
    area = np.sqrt(np.maximum(s * (s - a) * (s - b) * (s - c), 0))
    with np.errstate(divide="ignore"):
        return float(np.max(np.maximum(np.maximum(a, b), c) * s / (2 * np.sqrt(3) * area)))


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)
