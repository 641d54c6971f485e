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

    def __init__(self, centres, scalars, velocity=(0.0, 0.0, 0.0), times=None, scale=1.0):
        frames = len(centres[0])
        self.time = np.arange(frames, dtype=float) if times is None else np.asarray(times)
        self.configuration = "adhesion: {depth: 1, width: 0.1}\n"
        self.statistics = np.tile(np.arange(8.0) + 40, (frames, 1))
        self.cells = []
        for i, path in enumerate(centres):
            cell = {"id": i, "frames": np.arange(frames), "first_frame": 0,
                    "surface_triangles": FACES, "triangles": FACES,
                    "surface_positions": np.array([OCTAHEDRON + c for c in path]),
                    "positions": np.array([scale * OCTAHEDRON + c for c in path]),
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


def test_pressure_rate_over_the_last_interval_and_the_control_edge_length():
    v = 4 * np.pi / 3
    tr = Frames([[(0, 0, 0)] * 3, [(5, 0, 0)] * 3],
                [{"pressure": [9, 2, 2.5], "volume": [v] * 3, "area": [1] * 3, "contact_area": [0] * 3},
                 {"pressure": [9, 4, 3.0], "volume": [v] * 3, "area": [1] * 3, "contact_area": [0] * 3}],
                times=[0.0, 1.0, 1.25], scale=0.3)
    got = observables.last_frame(tr, ["pressure_rate", "edge_length"])
    # (0.5 / 0.25 - 1 / 0.25) / 2: the last interval only, signed, mean over the cells.
    assert got["pressure_rate"] == pytest.approx((2.0 - 4.0) / 2)
    # The control net's edges (an octahedron of circumradius 0.3), not the limit surface's.
    assert got["edge_length"] == pytest.approx(0.3 * np.sqrt(2))
    with pytest.raises(ValueError, match="the frame before"):
        observables.last_frame(Frames([[(0, 0, 0)]], [{"pressure": [1], "volume": [v], "area": [1],
                                                         "contact_area": [0]}]), ["pressure_rate"])


def test_aspect_ratio_is_the_worst_control_triangle_of_the_living_cells():
    v = 4 * np.pi / 3
    tr = Frames([[(0, 0, 0)], [(5, 0, 0)]], [{"pressure": [1], "volume": [v], "area": [1], "contact_area": [0]}] * 2)
    assert observables.last_frame(tr, ["aspect_ratio"])["aspect_ratio"] == pytest.approx(1.0)  # equilateral faces
    tr.cells[1]["positions"] = tr.cells[1]["positions"] * np.array([1.0, 1.0, 3.0])
    # Every face of the stretched octahedron: base sqrt 2, legs sqrt 10, height sqrt 9.5.
    base, leg = np.sqrt(2), np.sqrt(10)
    inradius = base * np.sqrt(9.5) / 2 / ((base + 2 * leg) / 2)
    assert observables.last_frame(tr, ["aspect_ratio"])["aspect_ratio"] == pytest.approx(leg / (2 * np.sqrt(3) * inradius))


def test_at_frame_is_that_frame_and_the_last_frame_the_last():
    v = 4 * np.pi / 3
    tr = Frames([[(0, 0, 0)] * 3, [(5, 0, 0), (7, 0, 0), (9, 0, 0)]],
                [{"pressure": [9, 2, 2.5], "volume": [v] * 3, "area": [1] * 3, "contact_area": [0] * 3},
                 {"pressure": [9, 4, 3.0], "volume": [v] * 3, "area": [1] * 3, "contact_area": [0] * 3}],
                times=[0.0, 1.0, 1.25])
    names = ["time", "pressure_rate", "largest_centre_distance", "pressure:1"]
    middle = observables.at_frame(tr, names, 1)
    # Frame 1's own values, its rate over the interval before it (0 -> 1), not the last one's.
    assert middle == pytest.approx({"time": 1.0, "pressure_rate": (-7.0 - 5.0) / 2, "largest_centre_distance": 7.0,
                                    "pressure:1": 4.0})
    assert observables.at_frame(tr, names, 2) == observables.last_frame(tr, names)
    with pytest.raises(ValueError, match="frame 3 is not in"):
        observables.at_frame(tr, names, 3)


def test_frame_zero_from_the_origin_file():
    # A run continued in a second file: r0 is the start's, not the second file's first frame.
    start = pair(6.0)
    later = pair(6.0)
    for c in later.cells:
        c["volume"] = c["volume"] * 8  # r0 would be 4 from this file
    assert observables.last_frame(later, ["largest_centre_distance"])["largest_centre_distance"] == pytest.approx(1.5)
    assert observables.last_frame(later, ["largest_centre_distance"], start)["largest_centre_distance"] == pytest.approx(3.0)
    # The series command's frames, every one of them normalised by the origin's r0; frame 0's
    # undefined pressure_rate is None, not an error.
    from activesurf.commands.series import series
    rows = series(later, ["largest_centre_distance", "pressure_rate"], origin=start)
    assert [f for f, _ in rows] == [0, 1]
    assert [v["largest_centre_distance"] for _, v in rows] == pytest.approx([2.5, 3.0])
    assert rows[0][1]["pressure_rate"] is None and rows[1][1]["pressure_rate"] == pytest.approx(1.0)


def test_names():
    assert observables.check_name("pressure:3") is None
    assert "unknown observable" in observables.check_name("presure")
    assert "only" in observables.check_name("time:0")
    with pytest.raises(ValueError, match="no cell 7"):
        observables.last_frame(pair(6.0), ["pressure:7"])
    with pytest.raises(ValueError, match="not a sheet"):
        observables.last_frame(pair(6.0), ["sheet_ratio"])


def test_contact_roughness_zero_for_flat_contact_and_the_bulge_for_a_curved_one():
    # Two square grids facing each other 0.2 apart (within r_min + l = 0.4): the contact
    # regions are the grids themselves. Flat: 0. One bent to a paraboloid of sag s: the
    # area-weighted RMS distance from its best plane, known in closed form for a grid.
    n = 21
    u = np.linspace(-1, 1, n)
    U, V = np.meshgrid(u, u)
    faces = np.array([[i * n + j, i * n + j + 1, (i + 1) * n + j] for i in range(n - 1) for j in range(n - 1)] +
                     [[i * n + j + 1, (i + 1) * n + j + 1, (i + 1) * n + j] for i in range(n - 1) for j in range(n - 1)])

    def sheet_at(z):
        return np.column_stack([U.ravel(), V.ravel(), z.ravel()])

    def frames(bottom, top):
        tr = Frames([[(0, 0, 0)], [(0, 0, 0)]], [{k: [1.0] for k in ("pressure", "volume", "area", "contact_area")}] * 2)
        tr.configuration = "adhesion: {depth: 1, width: 0.1}\n"
        for c, points in zip(tr.cells, (bottom, top)):
            c["surface_positions"], c["surface_triangles"] = points[None], faces
            c["meshes"] = [c]
        return tr

    flat = frames(sheet_at(0 * U), sheet_at(0 * U + 0.2))
    assert observables.last_frame(flat, ["contact_roughness"])["contact_roughness"] < 1e-12
    sag = 0.05
    bent = frames(sheet_at(0 * U), sheet_at(0.2 + sag * (U**2 + V**2) / 2))
    got = observables.last_frame(bent, ["contact_roughness"])["contact_roughness"]
    # The bent grid: z = s r^2 / 2 over [-1, 1]^2 deviates from its mean plane with RMS
    # s/2 * std(u^2 + v^2) = s/2 * sqrt(2 * 4/45); the flat one 0: mean of the two.
    expected = (sag / 2 * np.sqrt(2 * 4 / 45)) / 2
    assert got == pytest.approx(expected, rel=0.05)


def test_contact_gap_along_the_line_of_centres_over_the_pairs_in_range():
    # Octahedra (circumradius 1) on the diagonal (1, 1, 1): from the centre the diagonal
    # meets a face at its centroid, 1/sqrt(3) away. Centres s apart: gap s - 2/sqrt(3).
    # A third cell far off is out of range (r_min + 3 l = 0.6 for l = 0.1) and not counted.
    u = np.ones(3) / np.sqrt(3)
    gap = 0.13
    s = 2 / np.sqrt(3) + gap
    v = 4 * np.pi / 3
    tr = Frames([[tuple(0 * u)], [tuple(s * u)], [(10.0, 0, 0)]],
                [{k: [1.0] for k in ("pressure", "area", "contact_area")} | {"volume": [v]}] * 3)
    assert observables.last_frame(tr, ["contact_gap"])["contact_gap"] == pytest.approx(gap, rel=1e-12)
    # Along the x axis the ray meets a vertex (three faces' corner): the same crossing.
    tr = Frames([[(0, 0, 0)], [(2.3, 0, 0)]], [{k: [1.0] for k in ("pressure", "volume", "area", "contact_area")}] * 2)
    assert observables.last_frame(tr, ["contact_gap"])["contact_gap"] == pytest.approx(0.3, rel=1e-12)
    far = Frames([[(0, 0, 0)], [(2.7, 0, 0)]], [{k: [1.0] for k in ("pressure", "volume", "area", "contact_area")}] * 2)
    with pytest.raises(ValueError, match="potential's range"):
        observables.last_frame(far, ["contact_gap"])
