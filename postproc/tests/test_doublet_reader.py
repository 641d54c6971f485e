"""The doublet observables read from a (synthetic) trajectory: D~ and alpha from the stored
configuration, contact fraction, centre distance, mesh size."""
import h5py
import numpy as np
import pytest

from activesurf.doublet import Doublet

CONFIG = """adhesion: {depth: 2.0, width: 0.1, r_min: 0.3}
cells:
  - {tension: 1.3}
  - {tension: 0.7}
"""


def write(path, config=CONFIG, cells=2):
    tet = np.array([[0, 1, 2], [0, 3, 1], [1, 3, 2], [0, 2, 3]], dtype=np.int32)
    unit = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    with h5py.File(path, "w") as f:
        f.attrs["configuration"] = config.encode()
        f["time"] = np.array([0.0, 1.0])
        f["statistics"] = np.zeros((2, 8))
        for c in range(cells):
            g = f.create_group(f"cells/{c}")
            g["triangles"] = tet
            shift = np.array([3.0 * c, 0, 0])
            g["positions"] = np.stack([unit + shift, unit + shift * (1 - 0.1 * 1)])
            g["velocities"] = np.zeros((2, 4, 3))
            g["scalars"] = np.array([[2.0, 1.0, 10.0, 5.0, 0.0, 0.0], [1.9, 1.0, 10.0, 5.0, -0.3, 2.5]])


def test_parameters_and_observables(tmp_path):
    write(tmp_path / "d.h5")
    d = Doublet(tmp_path / "d.h5")
    assert d.d_tilde == pytest.approx(2.0 * 0.3 * 0.1 / 1.0)  # gamma_bar = mean tension
    assert d.alpha == pytest.approx(0.3)
    assert d.contact_fraction[:, -1] == pytest.approx([0.25, 0.25])
    assert d.centre_distance == pytest.approx([3.0, 2.7])
    edges = [1, 1, 1, np.sqrt(2), np.sqrt(2), np.sqrt(2)]
    assert d.mean_edge_length == pytest.approx(np.mean(edges))
    f = d.final()
    assert f["pressure"] == pytest.approx([1.9, 1.9])


def test_rejects_runs_without_adhesion_or_with_other_cell_counts(tmp_path):
    write(tmp_path / "a.h5", config="cells:\n  - {tension: 1}\n  - {tension: 1}\n")
    with pytest.raises(ValueError, match="no adhesion section"):
        Doublet(tmp_path / "a.h5")
    write(tmp_path / "b.h5", cells=1)
    with pytest.raises(ValueError, match="a doublet has 2 cells"):
        Doublet(tmp_path / "b.h5")
