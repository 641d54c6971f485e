"""The summary's observables on frames whose values are known by construction."""
import numpy as np
import pytest

from activesurf import observables
from activesurf.trajectory import Trajectory

# A closed, outward-oriented octahedron of circumradius 1.
OCTAHEDRON = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
FACES = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])


class Frames(Trajectory):
    """A trajectory in memory: cells given by centre per frame and the scalars of each frame."""

    def __init__(self, centres, scalars, velocity=(0.0, 0.0, 0.0), times=None):
        frames = len(centres[0])
        self.time = np.arange(frames, dtype=float) if times is None else np.asarray(times)
        self.configuration = "adhesion: {depth: 1, width: 0.1}\n"
        self.statistics = np.tile(np.arange(8.0) + 40, (frames, 1))
        self.cells = []
        for i, path in enumerate(centres):
            cell = {"id": i, "frames": np.arange(frames), "first_frame": 0,
                    "surface_triangles": FACES, "triangles": FACES,
                    "surface_positions": np.array([OCTAHEDRON + c for c in path]),
                    "surface_velocities": np.tile(np.asarray(velocity, float), (frames, 6, 1))}
            for name in ("pressure", "volume", "area", "contact_area"):
                cell[name] = np.asarray(scalars[i][name], float)
            cell["meshes"] = [cell]
            self.cells.append(cell)


def pair(distance_last):
    v = 4 * np.pi / 3 * 2.0**3  # volume-equivalent radius 2
    return Frames([[(0, 0, 0), (0, 0, 0)], [(5, 0, 0), (distance_last, 0, 0)]],
                  [{"pressure": [1, 2], "volume": [v, v], "area": [10, 20], "contact_area": [0, 5]},
                   {"pressure": [3, 4], "volume": [v, v], "area": [10, 40], "contact_area": [0, 4]}],
                  velocity=(0.0, 3.0, 4.0))


def test_last_frame_values():
    got = observables.last_frame(pair(6.0), ["time", "cells", "steps", "pressure", "pressure:1", "contact_fraction",
                                             "contact_fraction:0", "largest_centre_distance", "mean_speed",
                                             "reduced_volume:1"])
    assert got["time"] == 1.0 and got["cells"] == 2 and got["steps"] == 40
    assert got["pressure"] == pytest.approx(3.0) and got["pressure:1"] == pytest.approx(4.0)
    assert got["contact_fraction"] == pytest.approx((5 / 20 + 4 / 40) / 2)
    assert got["contact_fraction:0"] == pytest.approx(0.25)
    # Distance 6 of the volume centroids over r0 = 2 (frame 0's volume-equivalent radius).
    assert got["largest_centre_distance"] == pytest.approx(3.0)
    assert got["mean_speed"] == pytest.approx(5.0)
    v = 4 * np.pi / 3 * 8
    assert got["reduced_volume:1"] == pytest.approx(6 * np.sqrt(np.pi) * v / 40**1.5)


def test_frame_zero_from_the_origin_file():
    # A run continued in a second file: r0 is the start's, not the second file's first frame.
    start = pair(6.0)
    later = pair(6.0)
    for c in later.cells:
        c["volume"] = c["volume"] * 8  # r0 would be 4 from this file
    assert observables.last_frame(later, ["largest_centre_distance"])["largest_centre_distance"] == pytest.approx(1.5)
    assert observables.last_frame(later, ["largest_centre_distance"], start)["largest_centre_distance"] == pytest.approx(3.0)


def test_names():
    assert observables.check_name("pressure:3") is None
    assert "unknown observable" in observables.check_name("presure")
    assert "only" in observables.check_name("time:0")
    with pytest.raises(ValueError, match="no cell 7"):
        observables.last_frame(pair(6.0), ["pressure:7"])
    with pytest.raises(ValueError, match="not a sheet"):
        observables.last_frame(pair(6.0), ["sheet_ratio"])
