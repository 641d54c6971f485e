"""Observables of a doublet trajectory (activesurf-run with an adhesion section).

contact fraction   A_contact / A of each cell, with the energy-equivalent contact area of
                   docs/output-format.md (A includes the patch)
pressures          P of each cell (Lagrange multiplier of the volume constraint)
centres            mean of the control vertices of each cell (the paper's centre of mass is
                   the volume centroid; for the distance of two near-symmetric cells the two
                   agree to the mesh asymmetry)
reduced volume     v = 6 sqrt(pi) V / A^(3/2)
D~                 D r_min l / gamma_bar, gamma_bar the mean tension of the cells
"""
import numpy as np
import yaml

from activesurf.trajectory import Trajectory, edge_lengths, reduced_volume


class Doublet:
    def __init__(self, path):
        self.trajectory = t = Trajectory(path)
        if len(t.cells) != 2:
            raise ValueError(f"{path}: a doublet has 2 cells, this trajectory {len(t.cells)}")
        config = yaml.safe_load(t.configuration) or {}
        adhesion = config.get("adhesion")
        if not adhesion:
            raise ValueError(f"{path}: the scenario has no adhesion section")
        self.depth = float(adhesion["depth"])
        self.width = float(adhesion["width"])
        self.r_min = float(adhesion.get("r_min", 3 * self.width))
        self.tensions = [float(c["tension"]) for c in config["cells"]]
        self.gamma_bar = float(np.mean(self.tensions))
        self.d_tilde = self.depth * self.r_min * self.width / self.gamma_bar
        self.time = t.time
        self.contact_fraction = np.array([c["contact_area"] / c["area"] for c in t.cells])  # 2 x F
        self.pressure = np.array([c["pressure"] for c in t.cells])
        self.reduced_volume = np.array([reduced_volume(c["volume"], c["area"]) for c in t.cells])
        # Over every mesh a cell had (a remeshed cell: its frames on each, in order).
        self.centres = np.array([np.concatenate([m["positions"].mean(axis=1) for m in c["meshes"]])
                                 for c in t.cells])  # 2 x F x 3
        self.centre_distance = np.linalg.norm(self.centres[1] - self.centres[0], axis=1)
        # Mean control edge length h of the first frame (both cells share the mesh level here).
        tri, x = t.cells[0]["meshes"][0]["triangles"], t.cells[0]["meshes"][0]["positions"][0]
        self.mean_edge_length = float(edge_lengths(tri, x).mean())

    @property
    def alpha(self):
        """Tension asymmetry (gamma^1 - gamma^2) / (gamma^1 + gamma^2)."""
        g1, g2 = self.tensions
        return (g1 - g2) / (g1 + g2)

    def final(self):
        """The last frame's observables (cell 0 unless given per cell)."""
        return {
            "time": float(self.time[-1]),
            "d_tilde": self.d_tilde,
            "alpha": self.alpha,
            "contact_fraction": float(self.contact_fraction[0, -1]),
            "pressure": [float(p) for p in self.pressure[:, -1]],
            "centre_distance": float(self.centre_distance[-1]),
            "centres_x": [float(c) for c in self.centres[:, -1, 0]],
            "reduced_volume": [float(v) for v in self.reduced_volume[:, -1]],
        }
