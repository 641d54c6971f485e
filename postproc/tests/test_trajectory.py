import h5py
import numpy as np
import pytest

from activesurf.trajectory import Trajectory, reduced_volume


def write(path, frames=3, n=4, cut_time=False):
    with h5py.File(path, "w") as f:
        f.attrs["configuration"] = b"time: {end: 1}"
        t = np.arange(frames) * 0.5
        f["time"] = t[:-1] if cut_time else t
        f["statistics"] = np.zeros((frames, 8))
        g = f.create_group("cells/0")
        g["triangles"] = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
        g["positions"] = np.arange(frames * n * 3, dtype=float).reshape(frames, n, 3)
        g["velocities"] = np.zeros((frames, n, 3))
        g["scalars"] = np.tile([2.0, 4.0, 12.0, 13.0, -0.5, 0.25], (frames, 1))


def test_reads_frames_and_scalars(tmp_path):
    write(tmp_path / "t.h5")
    tr = Trajectory(tmp_path / "t.h5")
    assert tr.frames == 3
    assert tr.cells[0]["positions"].shape == (3, 4, 3)
    assert np.all(tr.cells[0]["pressure"] == 2.0)
    assert np.all(tr.cells[0]["contact_area"] == 0.25)
    assert tr.configuration.startswith("time:")


def test_a_frame_without_its_time_is_not_returned(tmp_path):
    # A killed run may have written a frame's cell data but not yet its time.
    write(tmp_path / "t.h5", cut_time=True)
    tr = Trajectory(tmp_path / "t.h5")
    assert tr.frames == 2
    assert tr.cells[0]["positions"].shape[0] == 2


def test_rejects_other_files(tmp_path):
    with h5py.File(tmp_path / "x.h5", "w") as f:
        f["a"] = 1
    with pytest.raises(ValueError, match="not an activesurf trajectory"):
        Trajectory(tmp_path / "x.h5")


def test_reduced_volume_of_a_sphere_is_one():
    r = 1.7
    assert reduced_volume(4 / 3 * np.pi * r**3, 4 * np.pi * r**2) == pytest.approx(1.0)
    assert reduced_volume(1.0, 10.0) < 1
