"""The spherical-cap doublet theory: beta of the potential, and the closed-form equilibrium
against a direct constrained minimisation of Eq. 36."""
import numpy as np
import pytest

from activesurf.doublet_theory import beta, cap_shape, doublet_equilibrium, free_energy, potential, zeta


def test_beta_matches_the_paper_and_depends_on_r_min_over_l_only():
    assert beta(3.0) == pytest.approx(10.7, abs=0.05)
    # zeta scales as D l^2 at fixed r_min / l: beta is the same for another width.
    D, l = 2.0, 0.04
    d = np.linspace(0.0, 0.24, 400)
    z = min(zeta(x, D, l, 3 * l) for x in d)
    assert -2 * np.pi * z / (D * 3 * l * l) == pytest.approx(beta(3.0), rel=1e-3)
    assert potential(3 * l, D, l, 3 * l) == pytest.approx(-D)
    assert potential(6 * l, D, l, 3 * l) == 0.0


def _minimum(d_tilde, b, volume):
    """min over r_c of Eq. 36 with h_c from the volume constraint (golden section)."""
    def h_of(r):
        roots = np.roots([1.0, 0.0, 3 * r * r, -6 * volume / np.pi])
        return max(x.real for x in roots if abs(x.imag) < 1e-9)

    def F(r):
        return free_energy(r, h_of(r), d_tilde, b)

    lo, hi, g = 1e-6, 1.5, (np.sqrt(5) - 1) / 2
    for _ in range(200):
        a, c = hi - g * (hi - lo), lo + g * (hi - lo)
        lo, hi = (lo, c) if F(a) < F(c) else (a, hi)
    r = 0.5 * (lo + hi)
    return r, h_of(r), F(r)


@pytest.mark.parametrize("d_tilde", [0.03, 0.1, 0.17])
def test_closed_form_is_the_constrained_minimum_of_the_free_energy(d_tilde):
    b = beta(3.0)
    V0 = 4 * np.pi / 3
    eq = doublet_equilibrium(d_tilde, b)
    r, h, F = _minimum(d_tilde, b, V0)
    assert r == pytest.approx(eq["r_c"], rel=1e-5)
    assert h == pytest.approx(eq["h_c"], rel=1e-5)
    # The pressure is the Lagrange multiplier: dF_min / dV0 = 2 P (two cells).
    dV = 1e-4
    dF = (_minimum(d_tilde, b, V0 + dV)[2] - _minimum(d_tilde, b, V0 - dV)[2]) / (2 * dV)
    assert dF / 2 == pytest.approx(eq["pressure"], rel=1e-4)


def test_limits_touching_spheres_and_hemispheres_at_the_buckling_threshold():
    b = beta(3.0)
    zero = doublet_equilibrium(0.0, b)
    assert zero["contact_fraction"] == pytest.approx(0.0, abs=1e-12)
    assert zero["pressure"] == pytest.approx(2.0)
    half = doublet_equilibrium(2 / b, b)
    assert half["contact_fraction"] == pytest.approx(1 / 3)
    R, r_c, h_c = cap_shape(np.pi / 2)
    assert r_c == pytest.approx(h_c) and r_c == pytest.approx(R)
    with pytest.raises(ValueError, match="outside the range"):
        doublet_equilibrium(1.0, b)


@pytest.mark.parametrize("width", [0.1, 0.04])
def test_patch_gap_is_where_the_energy_per_area_is_stationary_under_the_pressure(width):
    from activesurf.doublet_theory import patch_gap
    r_min, depth = 3 * width, 0.14 / (3 * width * width)  # D~ = 0.14, as in Fig. 4E
    d_star = r_min - width * np.log(2)
    assert patch_gap(0.0, depth, width, r_min) == pytest.approx(d_star, rel=1e-9)
    for P in (0.5, 1.75, 4.0):
        d = patch_gap(P, depth, width, r_min)
        assert 0 < d < d_star
        # d (2 pi zeta + P d) / dd = 0, with zeta's derivative by central differences of the
        # integral of Eq. 37 (not of the integrand the solver uses).
        h = 1e-5 * width
        slope = 2 * np.pi * (zeta(d + h, depth, width, r_min, 2000) - zeta(d - h, depth, width, r_min, 2000)) / (2 * h)
        assert slope + P == pytest.approx(0.0, abs=1e-4 * P)
    # More pressure, a narrower patch.
    assert patch_gap(4.0, depth, width, r_min) < patch_gap(0.5, depth, width, r_min)


def test_cap_centroid_against_a_quadrature_of_the_cap_and_the_doublet_distance():
    from activesurf.doublet_theory import cap_centroid_height, doublet_centre_distance
    R = 1.3
    assert cap_centroid_height(R, R) == pytest.approx(3 * R / 8)  # hemisphere
    assert cap_centroid_height(R, 2 * R) == pytest.approx(R)  # the whole sphere, from its bottom
    for h in (0.4, 1.7):  # below and above a hemisphere: slices pi (R^2 - z^2) dz over the cap
        z = np.linspace(R - h, R, 20001)
        area = np.pi * (R * R - z * z)
        centroid = np.trapz(area * z, z) / np.trapz(area, z)
        assert cap_centroid_height(R, h) == pytest.approx(centroid - (R - h), rel=1e-7)
    b = beta(3.0)
    eq = doublet_equilibrium(0.14, b)
    R = 2 / eq["pressure"]
    assert doublet_centre_distance(0.14, b, 0.1) - doublet_centre_distance(0.14, b, 0.0) == pytest.approx(0.1)
    assert doublet_centre_distance(0.14, b, 0.0) == pytest.approx(2 * cap_centroid_height(R, eq["h_c"]))


def test_buckling_threshold_is_two_over_beta_without_bending_and_solves_its_fixed_point():
    from activesurf.doublet_theory import CLAMPED_DISC, SUPPORTED_DISC, buckling_threshold
    b = beta(3.0)
    assert buckling_threshold(0.0, b) == pytest.approx(2 / b, rel=1e-12)
    for kappa in (1e-3, 1e-2):
        d = buckling_threshold(kappa, b)
        r_c = doublet_equilibrium(d, b)["r_c"]
        assert b * d - 2 == pytest.approx(2 * CLAMPED_DISC * kappa / r_c**2, rel=1e-9)
        # A simply supported edge buckles at a lower load than a clamped one.
        assert 2 / b < buckling_threshold(kappa, b, SUPPORTED_DISC) < d
