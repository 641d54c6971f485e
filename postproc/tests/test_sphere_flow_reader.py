import h5py
import numpy as np
import pytest

from activesurf.sphere_flow import plot_convergence, read_level, read_sphere_flow


def write_file(path, kappas=(0.0, 1.0)):
    with h5py.File(path, "w") as f:
        for k, kappa in enumerate(kappas):
            g = f.create_group(f"case_{k}")
            g.attrs["kappa"] = kappa
            rows = []
            for level, h in ((2, 0.3), (3, 0.15)):
                lg = g.create_group(f"level_{level}")
                n = 10 * 4**level + 2
                lg["positions"] = np.full((n, 3), level, dtype=float)
                lg["velocities"] = np.zeros((n, 3))
                lg["triangles"] = np.zeros((20 * 4**level, 3), dtype=np.int32)
                rows.append([level, h, (1 + kappa) * h**2, h**2])
            g["convergence"] = np.array(rows)


def test_reader_returns_the_table_in_case_order(tmp_path):
    path = tmp_path / "flow.h5"
    write_file(path)
    cases = read_sphere_flow(path)
    assert [c["kappa"] for c in cases] == [0.0, 1.0]
    assert list(cases[1]["level"]) == [2, 3]
    assert np.allclose(cases[1]["error"], 2 * np.array([0.3, 0.15]) ** 2)
    pos, vel, tri = read_level(path, 0, 3)
    assert pos.shape == (642, 3) and np.all(pos == 3)
    assert tri.shape == (1280, 3)


def test_reader_rejects_a_file_without_cases(tmp_path):
    path = tmp_path / "other.h5"
    with h5py.File(path, "w") as f:
        f["x"] = np.zeros(3)
    with pytest.raises(ValueError, match="no case_<k> groups"):
        read_sphere_flow(path)


def test_plot_draws_the_file_s_errors_against_h(tmp_path):
    path = tmp_path / "flow.h5"
    write_file(path)
    png = tmp_path / "fig.png"
    drawn = plot_convergence(read_sphere_flow(path), png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    h = np.array([0.3, 0.15])
    for kappa in (0.0, 1.0):
        x, y = drawn[(0, f"full, kappa~={kappa:g}")]
        assert np.array_equal(x, h) and np.allclose(y, (1 + kappa) * h**2)
        x, y = drawn[(0, f"gradient-driven, kappa~={kappa:g}")]
        assert np.array_equal(x, h) and np.allclose(y, h**2)
    x, y = drawn[(0, "h^2")]
    assert np.allclose(y / y[0], (h / h[0]) ** 2)
