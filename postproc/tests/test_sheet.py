"""Sheet observables on shapes whose answers are known, and the simple theories of Fig. 5E."""
import numpy as np
import pytest

from activesurf import sheet


def sphere(radius=1.0, n=40, centre=(0.0, 0.0, 0.0)):
    """A UV sphere (outward triangles)."""
    th, ph = np.linspace(0, np.pi, n + 1), np.linspace(0, 2 * np.pi, 2 * n, endpoint=False)
    pts = [[0, 0, radius]]
    for t in th[1:-1]:
        for p in ph:
            pts.append([radius * np.sin(t) * np.cos(p), radius * np.sin(t) * np.sin(p), radius * np.cos(t)])
    pts.append([0, 0, -radius])
    pts = np.array(pts) + np.asarray(centre)
    m = 2 * n
    tri = [[0, 1 + k, 1 + (k + 1) % m] for k in range(m)]
    for r in range(n - 2):
        a0, b0 = 1 + r * m, 1 + (r + 1) * m
        for k in range(m):
            a, a1, b, b1 = a0 + k, a0 + (k + 1) % m, b0 + k, b0 + (k + 1) % m
            tri += [[a, b, b1], [a, b1, a1]]
    last = len(pts) - 1
    tri += [[last, b0 + (k + 1) % m, b0 + k] for k in range(m)]
    return pts, np.array(tri)


def hemisphere(radius=1.0, n=60):
    """A closed half ball z >= 0: the dome flattened onto z = 0 below the equator."""
    p, t = sphere(radius, n)
    q = p.copy()
    q[:, 2] = np.maximum(q[:, 2], 0.0)
    return q, t


def test_polarity_vanishes_for_a_sphere_and_is_minus_r_over_24_for_a_half_ball():
    p, t = sphere(1.3, 40, centre=(0.2, -0.1, 0.5))
    assert np.linalg.norm(sheet.polarity(p, t)) < 1e-3
    # Half ball: surface centroid (dome 2 pi R^2 at R/2, disc pi R^2 at 0) R/3, volume
    # centroid 3R/8: P_z = R/3 - 3R/8 = -R/24.
    q, s = hemisphere(1.0, 80)
    assert sheet.polarity(q, s)[2] == pytest.approx(-1 / 24, rel=0.02)


def test_lateral_area_is_the_facing_part_of_two_flattened_cells():
    # Two half balls facing each other across a gap of 0.1: the flat discs (area pi) adhere;
    # of the domes only a band of height ~0.01 at the rim lies within 0.11 (area ~0.06).
    q, s = hemisphere(1.0, 80)
    top = q.copy()
    top[:, 2] += 0.05
    bottom = q.copy()
    bottom[:, 2] = -bottom[:, 2] - 0.05
    bottom_t = s[:, ::-1]  # the mirror image keeps outward triangles
    A = sheet.lateral_areas([(top, s), (bottom, bottom_t)], 0.11)
    assert A == pytest.approx([np.pi, np.pi], rel=0.05)
    far = top.copy()
    far[:, 2] += 3.0
    assert sheet.lateral_areas([(far, s), (bottom, bottom_t)], 0.11) == pytest.approx([0.0, 0.0])


def test_inner_cells_of_a_hexagonal_lattice_are_the_sixteen_with_six_neighbours():
    s = 2.4
    centres = [(s * (i + 0.5 * (j % 2)), s * np.sqrt(3) / 2 * j, 0.0) for j in range(6) for i in range(6)]
    inner = sheet.inner_cells(centres, s)
    assert len(inner) == 16
    assert all(1 <= k % 6 <= 4 and 1 <= k // 6 <= 4 for k in inner)


def test_prism_theory_is_the_numerical_minimum_of_its_energy():
    for g in (0.95, 0.8, 0.6):
        a = np.linspace(0.3, 3.0, 200001)
        F = 3 * np.sqrt(3) * a**2 + g * 4 * sheet.V0 / (np.sqrt(3) * a)
        a_min = a[np.argmin(F)]
        h = sheet.V0 / (1.5 * np.sqrt(3) * a_min**2)
        assert 2 * 1.5 * np.sqrt(3) * a_min**2 / (6 * a_min * h) == pytest.approx(sheet.prism_ratio(g), rel=1e-4)


@pytest.mark.parametrize("body", ["cylinder", "prism"])
def test_capped_theories_are_stationary_and_flatten_the_cells_as_the_lateral_tension_drops(body):
    ratios = sheet.capped_ratio(body, [0.9, 0.8, 0.7])
    assert np.all(np.diff(ratios) < 0), "lower lateral tension: more columnar cells"
    s, theta = sheet.capped_minimum(body, 0.8)
    F = float(sheet.capped_energy(body, 0.8, s, theta))
    for ds, dt in ((1e-3, 0), (-1e-3, 0), (0, 1e-3), (0, -1e-3)):
        assert float(sheet.capped_energy(body, 0.8, s + ds, theta + dt)) >= F - 1e-9
    # Caps add apico-basal area: the ratio exceeds the flat-topped prism's.
    assert ratios[1] > sheet.prism_ratio(0.8)
