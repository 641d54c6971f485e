"""Reader for activesurf-run trajectories (docs/output-format.md)."""
import h5py
import numpy as np


class Trajectory:
    """Frames of a run: times, and per cell (by increasing id) positions/velocities
    (F_c x N x 3) of the control points, triangles (T x 3), scalars (pressure, volume, area,
    energy, adhesion energy share and energy-equivalent contact area; F_c each), and the limit
    surface as simulated: surface_positions/surface_velocities (F_c x M x 3), surface_triangles
    (4T x 3) — absent (None) in files written before they were added. F_c is the number of
    frames the cell lives in: the frames first_frame, first_frame + 1, ... (`frames`, indices
    into `time`); a cell of a run without divisions lives in every frame. Each cell also has
    its lineage: id, parent (-1 for a scenario cell), birth_time, generation, founder (the
    scenario cell it descends from) and birth_volume. Opens files that are still being written
    (HDF5 SWMR) or were cut short by a killed run."""

    def __init__(self, path):
        self.path = str(path)
        with h5py.File(self.path, "r", swmr=True) as f:
            if "time" not in f or "cells" not in f:
                raise ValueError(f"{self.path}: not an activesurf trajectory (no /time or /cells)")
            self.time = np.asarray(f["time"])
            self.configuration = _text(f.attrs.get("configuration", b""))
            self.statistics = np.asarray(f["statistics"])[: len(self.time)]
            self.cells = []
            for name in sorted(f["cells"].keys(), key=int):
                g = f["cells"][name]
                first = int(g.attrs.get("first_frame", 0))
                # Cell data is written before the time: trim to the complete frames.
                n = max(0, min(g["scalars"].shape[0], len(self.time) - first))
                scalars = np.asarray(g["scalars"])[:n]
                self.cells.append({
                    "id": int(name),
                    "parent": int(g.attrs.get("parent", -1)),
                    "birth_time": float(g.attrs.get("birth_time", 0.0)),
                    "generation": int(g.attrs.get("generation", 0)),
                    "founder": int(g.attrs.get("founder", int(name))),
                    "birth_volume": float(g.attrs.get("birth_volume", 0.0)),
                    "first_frame": first,
                    "frames": np.arange(first, first + n),
                    "triangles": np.asarray(g["triangles"]),
                    "positions": np.asarray(g["positions"])[:n],
                    "velocities": np.asarray(g["velocities"])[:n],
                    "pressure": scalars[:, 0],
                    "volume": scalars[:, 1],
                    "area": scalars[:, 2],
                    "energy": scalars[:, 3],
                    "adhesion_energy": scalars[:, 4],
                    "contact_area": scalars[:, 5],
                    "surface_triangles": np.asarray(g["surface_triangles"]) if "surface_triangles" in g else None,
                    "surface_positions": np.asarray(g["surface_positions"])[:n] if "surface_positions" in g else None,
                    "surface_velocities": np.asarray(g["surface_velocities"])[:n] if "surface_velocities" in g else None,
                })

    @property
    def frames(self):
        return len(self.time)

    def living(self, frame):
        """The cells living in `frame` (negative counts from the end), as (cell, row) pairs:
        cell["positions"][row] is that cell in that frame."""
        if frame < 0:
            frame += self.frames
        return [(c, frame - c["first_frame"]) for c in self.cells if c["first_frame"] <= frame < c["first_frame"] + len(c["frames"])]


def reduced_volume(volume, area):
    """v = 6 sqrt(pi) V / A^(3/2): 1 for a sphere, smaller otherwise."""
    return 6 * np.sqrt(np.pi) * np.asarray(volume) / np.asarray(area) ** 1.5


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)
