import h5py
import numpy as np
import pytest

from activesurf.work_precision import plot_work_precision, read_work_precision


def write(path):
    rows = [[0, 1e-3, 1e-3, 2e-3, 0, 1.0, 50, 70, 30, 30],
            [0, 1e-5, 1e-5, 2e-5, 0, 2.0, 90, 120, 40, 40],
            [1, 0.1, 4e-4, 8e-3, 0, 10.0, 100, 250, 150, 150]]
    with h5py.File(path, "w") as f:
        f["work_precision"] = np.array(rows, dtype=float)


def test_reader_splits_methods(tmp_path):
    write(tmp_path / "wp.h5")
    s = read_work_precision(tmp_path / "wp.h5")
    assert list(s["ida"]["parameter"]) == [1e-3, 1e-5]
    assert s["euler"]["factorisations"][0] == 150


def test_reader_rejects_other_files(tmp_path):
    with h5py.File(tmp_path / "x.h5", "w") as f:
        f["a"] = 1
    with pytest.raises(ValueError, match="no /work_precision"):
        read_work_precision(tmp_path / "x.h5")


def test_plot_draws_error_against_wall_time_and_factorisations(tmp_path):
    write(tmp_path / "wp.h5")
    drawn = plot_work_precision(read_work_precision(tmp_path / "wp.h5"), tmp_path / "wp.png")
    assert (tmp_path / "wp.png").read_bytes()[:4] == b"\x89PNG"
    assert np.array_equal(drawn[(0, "ida")][0], [1.0, 2.0]) and np.array_equal(drawn[(0, "ida")][1], [2e-3, 2e-5])
    assert np.array_equal(drawn[(1, "ida")][0], [30, 40])
    assert np.array_equal(drawn[(0, "euler")][0], [10.0]) and np.array_equal(drawn[(1, "euler")][1], [8e-3])
