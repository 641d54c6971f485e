"""Aggregate observables on synthetic trajectories with known answers: spheres placed at
known centres that divide, so distances, reduced volumes and counts are known exactly."""

import h5py
import numpy as np

from activesurf.aggregate import cell_counts, largest_distance, mean_reduced_volume, plot_snapshot, volume_centroid
from activesurf.commands import aggregate as plot_aggregate
from activesurf.trajectory import Trajectory


def octahedron(centre, r):
    p = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float) * r + centre
    t = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return p, t


def write(path):
    """Cell 0 (centre 0) lives in frames 0-2; cell 1 (centre (3,0,0)) divides after frame 0
    into cells 2 and 3 at (3,0,0) -/+ (0,0,1) and (3,0,0) + (0,0,1); scalars give v."""
    centres = {0: [(0, 0, 0)] * 3, 1: [(3, 0, 0)], 2: [(3, 0, -1)] * 2, 3: [(3, 0, 2)] * 2}
    first = {0: 0, 1: 0, 2: 1, 3: 1}
    with h5py.File(path, "w") as f:
        f["time"] = np.array([0.0, 1.0, 2.0])
        f["statistics"] = np.zeros((3, 8))
        for c, cs in centres.items():
            g = f.create_group(f"cells/{c}")
            g.attrs["first_frame"] = first[c]
            g.attrs["generation"] = 1 if c >= 2 else 0
            p, t = octahedron(np.zeros(3), 0.5)
            g["triangles"] = t
            g["surface_triangles"] = t
            g["positions"] = np.array([octahedron(np.array(x, float), 0.5)[0] for x in cs])
            g["surface_positions"] = g["positions"][()]
            g["velocities"] = np.zeros((len(cs), 6, 3))
            g["surface_velocities"] = np.zeros((len(cs), 6, 3))
            # volume, area such that v = 6 sqrt(pi) V / A^1.5 is 0.5 for cell 0, 1.0 for the rest
            v = 0.5 if c == 0 else 1.0
            g["scalars"] = np.tile([0, v / (6 * np.sqrt(np.pi)), 1.0, 0, 0, 0], (len(cs), 1))


def test_volume_centroid_of_a_shifted_octahedron():
    p, t = octahedron(np.array([1.0, -2.0, 0.5]), 2.0)
    p[4, 2] += 1.0  # not symmetric in z any more: the centroid moves up by a quarter of that
    assert np.allclose(volume_centroid(p, t), [1.0, -2.0, 0.75])


def test_distance_volume_and_counts_follow_the_divisions(tmp_path):
    write(tmp_path / "a.h5")
    tr = Trajectory(tmp_path / "a.h5")
    assert list(cell_counts(tr)) == [2, 3, 3]
    assert np.allclose(largest_distance(tr), [3.0, np.hypot(3, 2), np.hypot(3, 2)])
    assert np.allclose(mean_reduced_volume(tr), [0.75, 2.5 / 3, 2.5 / 3])


def test_each_command_draws_what_it_computed(tmp_path):
    write(tmp_path / "a.h5")
    tr = Trajectory(tmp_path / "a.h5")
    drawn = plot_aggregate.plot_series("distance", [("a.h5", tr)], tmp_path / "d.png")
    (x, y), = drawn.values()
    assert np.array_equal(x, tr.time) and np.allclose(y, largest_distance(tr))
    drawn = plot_aggregate.plot_series("volume", [("a.h5", tr)], tmp_path / "v.png")
    (x, y), = drawn.values()
    assert np.allclose(y, mean_reduced_volume(tr))
    tr.configuration = "growth: {cycle_time: 4.0}"
    drawn = plot_aggregate.plot_series("volume", [("a.h5", tr)], tmp_path / "v.png", per_cycle=True)
    (x, y), = drawn.values()
    assert np.allclose(x, tr.time / 4.0)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ax = plt.figure().add_subplot(projection="3d")
    # The living cells of the frame, each coloured by its generation, or by its id.
    assert plot_snapshot(ax, tr, 2) == {0: 0, 2: 1, 3: 1}
    assert plot_snapshot(ax, tr, 0, colour_by="id") == {0: 0, 1: 1}
    assert len(ax.collections) == 5
    plt.close("all")
