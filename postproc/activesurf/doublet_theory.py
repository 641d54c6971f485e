"""The spherical-cap theory of an adhering doublet (paper Sec. 3.2, Eqs. 36-39).

Each cell is a sphere of radius R cut by the contact plane: a cap of base radius r_c and
height h_c (larger than a hemisphere below the threshold), V = pi h_c (3 r_c^2 + h_c^2) / 6.
The free energy Eq. 36 counts the free caps at tension gamma_bar, the patch's two cortices,
and the adhesion 2 pi zeta(d) per unit area of two parallel surfaces at distance d
(zeta of Eq. 37, minimal at d* = r_min - l ln 2):
    F = 2 gamma_bar pi (r_c^2 + h_c^2) + pi r_c^2 (2 gamma_bar + 2 pi zeta(d*)) - 2 P (V - V0).
Its minimum has the contact angle cos(theta) = gamma_l / gamma_bar = 1 - beta D~ / 2 (Young-
Dupre at the rim, Eq. 38), with beta = -2 pi zeta(d*) / (D r_min l) and D~ = D r_min l /
gamma_bar; beyond D~ = 2 / beta the contact tension is negative (Eq. 39: buckling).
Lengths in units of ell, with V0 = 4 pi ell^3 / 3 as in the paper.
"""
import numpy as np

_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


def potential(r, depth, width, r_min):
    """phi(r) of Eqs. 25-27: Morse (depth, width, minimum at r_min) times the C2 step that
    takes it to zero at r_min + 3 width."""
    r = np.asarray(r, dtype=float)
    morse = depth * ((1 - np.exp((r_min - r) / width)) ** 2 - 1)
    s = np.clip((r_min + 3 * width - r) / (3 * width), 0.0, 1.0)
    step = np.where(r <= r_min, 1.0, s**3 * (6 * s**2 - 15 * s + 10))
    return morse * step


def zeta(d, depth, width, r_min, panels=200):
    """Eq. 37: zeta(d) = int_0^inf r phi(sqrt(r^2 + d^2)) dr = int_d^r_cut rho phi(rho) d rho."""
    a, b = float(d), r_min + 3 * width
    if a >= b:
        return 0.0
    edges = np.linspace(a, b, panels + 1)
    mid, half = 0.5 * (edges[1:] + edges[:-1]), 0.5 * (edges[1:] - edges[:-1])
    rho = mid[:, None] + half[:, None] * _GL_X[None, :]
    return float(np.sum(half[:, None] * _GL_W[None, :] * rho * potential(rho, depth, width, r_min)))


def beta(r_min_over_l):
    """beta(r_min / l) = -2 pi min_d zeta(d) / (D r_min l), found by minimising zeta
    numerically (golden section); it does not depend on D or on l separately."""
    width, r_min = 1.0, float(r_min_over_l)
    lo, hi = 0.0, r_min + 3 * width
    g = (np.sqrt(5) - 1) / 2
    for _ in range(200):
        a, b = hi - g * (hi - lo), lo + g * (hi - lo)
        if zeta(a, 1.0, width, r_min) < zeta(b, 1.0, width, r_min):
            hi = b
        else:
            lo = a
    return -2 * np.pi * zeta(0.5 * (lo + hi), 1.0, width, r_min) / (r_min * width)


def cap_shape(theta, volume=4 * np.pi / 3):
    """Sphere radius R, base radius r_c and height h_c of a cap with contact angle theta
    (between the free surface and the contact plane at the rim) and the given volume."""
    c, s = np.cos(theta), np.sin(theta)
    unit_volume = np.pi * (1 + c) * (3 * s**2 + (1 + c) ** 2) / 6  # of R = 1
    R = (volume / unit_volume) ** (1.0 / 3.0)
    return R, R * s, R * (1 + c)


def doublet_equilibrium(d_tilde, beta_value, gamma_bar=1.0, volume=4 * np.pi / 3):
    """Equilibrium of Eq. 36 at adhesion D~: contact fraction A_contact / A of one cell (A
    includes its patch), pressure P = 2 gamma_bar / R, r_c, h_c and the contact angle."""
    cos_theta = 1 - 0.5 * beta_value * d_tilde
    if not -1 < cos_theta <= 1:
        raise ValueError(f"D~ = {d_tilde} is outside the range of the cap theory (0 <= D~ < 4 / beta)")
    theta = np.arccos(cos_theta)
    R, r_c, h_c = cap_shape(theta, volume)
    return {
        "contact_fraction": r_c**2 / (2 * r_c**2 + h_c**2),
        "pressure": 2 * gamma_bar / R,
        "r_c": r_c,
        "h_c": h_c,
        "theta": theta,
    }


def cap_centroid_height(R, h_c):
    """Distance of the volume centroid of a spherical cap (sphere radius R, height h_c, any
    h_c in [0, 2R]) from its base plane: with the sphere's centre at 0 and the cap over
    z in [R - h_c, R], the centroid is at z = 3 (2R - h_c)^2 / (4 (3R - h_c))."""
    return 3 * (2 * R - h_c) ** 2 / (4 * (3 * R - h_c)) - (R - h_c)


def doublet_centre_distance(d_tilde, beta_value, gap, gamma_bar=1.0, volume=4 * np.pi / 3):
    """The cap theory's distance between the cells' volume centroids when the patch's two
    faces are `gap` apart (Fig. 4E): each cap's centroid height over its base, twice, plus
    the gap."""
    eq = doublet_equilibrium(d_tilde, beta_value, gamma_bar, volume)
    R = 2 * gamma_bar / eq["pressure"]
    return 2 * cap_centroid_height(R, eq["h_c"]) + gap


# The smallest buckling load of a clamped circular plate, N a^2 / B = j_{1,1}^2 (j_{1,1}: the
# first zero of the Bessel function J_1), and of a simply supported one (Poisson ratio 0.3).
CLAMPED_DISC = 3.831706**2
SUPPORTED_DISC = 4.198


def buckling_threshold(kappa_tilde, beta_value, disc_load=CLAMPED_DISC, gamma_bar=1.0):
    """An estimate (ours, not the paper's) of how bending raises the buckling threshold D~ = 2 /
    beta of Eq. 39. The patch is two cortices at a fixed gap: tension 2 gamma_bar + 2 pi
    zeta(d*) = gamma_bar (2 - beta D~), bending rigidity 2 kappa. A disc of the cap theory's
    radius r_c under that (negative) tension buckles once beta D~ - 2 > disc_load 2 kappa~ / r_c^2
    (a plate's buckling load, the edge held as the disc_load says); r_c depends on D~, so the
    threshold is the fixed point D~ = (2 + 2 disc_load kappa~ / r_c(D~)^2) / beta."""
    d = 2 / beta_value
    for _ in range(200):
        r_c = doublet_equilibrium(min(d, 3.999 / beta_value), beta_value, gamma_bar)["r_c"]
        d_next = (2 + 2 * disc_load * kappa_tilde / r_c**2) / beta_value
        if abs(d_next - d) < 1e-13:
            break
        d = d_next
    return d


def free_energy(r_c, h_c, d_tilde, beta_value, gamma_bar=1.0):
    """Eq. 36 at the optimal separation, without the constraint term: the caps and the
    patch, 2 pi zeta(d*) = -beta D~ gamma_bar."""
    patch_tension = 2 * gamma_bar - beta_value * d_tilde * gamma_bar
    return 2 * gamma_bar * np.pi * (r_c**2 + h_c**2) + np.pi * r_c**2 * patch_tension


def patch_gap(pressure, depth, width, r_min):
    """The separation d of a flat adhesion patch held by the pressure P (Fig. 4E): two
    parallel surfaces at distance d have the adhesion energy 2 pi zeta(d) per unit area, and
    the pressure pushes them together, so d makes 2 pi zeta(d) + P d stationary:
    2 pi d phi(d) = P. Without pressure that is d* = r_min - l ln 2 (phi(d*) = 0); the
    pressure squeezes the patch into the repulsive part of phi, d < d*. Tension and bending
    do not enter: the patch is flat. Bisection on (0, d*], where 2 pi d phi(d) - P falls
    monotonically from +infinity to -P."""
    if pressure < 0:
        raise ValueError(f"patch_gap: pressure {pressure} < 0 (the patch would open)")
    lo, hi = 0.0, r_min - width * np.log(2.0)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if 2 * np.pi * mid * potential(mid, depth, width, r_min) > pressure:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
